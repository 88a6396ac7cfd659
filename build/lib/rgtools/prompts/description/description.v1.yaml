# Description creation, the paper's first step: functions, physical attributes and typical uses of an
# object and of each of its parts. The answer fills `description` / `part_descriptions` in a catalog.
id: description
version: 1
model_hint: any instruction-tuned chat model
params:
  temperature: 0.2
  top_p: 1.0
  seed: 0
  max_tokens: 600
response_schema: description.v1.schema.json
system: |-
  You describe household objects for a robot-grasping dataset. Be factual and concrete. Reply with JSON only,
  matching the given schema.
user: |-
  Object: {{ object_name }} (category: {{ category }})
  {%- if parts %}
  Parts: {{ parts | join(", ") }}
  {%- endif %}
  {%- if notes %}
  Notes on this particular object: {{ notes }}
  {%- endif %}

  Write one or two sentences describing the object: what it is for, its physical attributes (shape, size,
  material, colour where known) and its typical uses. Example: "A handheld cutting instrument with two crossing
  metal blades pivoted together, typically used for cutting paper or fabric."
  {%- if parts %}
  Then, for each part, one sentence on where it is, what it is for and how a person holds or uses it.
  {%- endif %}
  Answer as {"description": string, "parts": {part name: string}}.
