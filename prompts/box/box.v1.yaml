# Zero-shot target box for the modular baseline "VLM box -> GR-ConvNet" (the paper's LLaVA -> GR-ConvNet:
# "LLaVA takes an image and an instruction as the input and is prompted to output a bounding box of the target
# object in the image"). The image (the model's input crop, PNG) is attached to the user message.
# Variables: instruction, width, height (pixels), target ("object" or "object or object part").
id: box
version: 1
model_hint: any vision-language chat model (LLaVA-1.6, Qwen2-VL, ...) behind an OpenAI-compatible server
params:
  temperature: 0.0
  seed: 0
  max_tokens: 64
response_schema: box.v1.schema.json
system: |-
  You are the vision module of a robot. You find things in images and answer with bounding boxes in pixel
  coordinates. Reply with JSON only.
user: |-
  The image is {{ width }} x {{ height }} pixels; (0, 0) is its top-left corner, x grows to the right and y down.
  A person tells the robot: "{{ instruction }}"
  Which {{ target }} in the image should the robot grasp to do this? Answer with its bounding box in pixel
  coordinates as {"box": [x0, y0, x1, y1]} (x0 < x1, y0 < y1).
