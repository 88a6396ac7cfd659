# Generation of implicit instructions for one target (object or part), after the paper's GPT-4 prompt:
# exactly 5 indirect questions about the target's function or design and 5 indirect instructions that
# describe actions or uses, none of which names the target. A change of wording is a new version file.
id: instructions
version: 1
model_hint: gpt-4o or any instruction-tuned chat model (vLLM, llama.cpp, Ollama)
params:
  temperature: 0.7
  top_p: 0.95
  seed: 0
  max_tokens: 800
response_schema: instructions.v1.schema.json
banned_terms_policy: >-
  No text may contain the target object's name, category, brand or synonyms, nor for a part target the
  part's name; `rgtools instructions validate` checks this with the lexicon after generation.
system: |-
  You write training data for a household robot that grasps objects from spoken requests. Users rarely name
  what they want: they describe a need, a use or a property, and the robot must infer the object (or the part
  of it) to grasp. Reply with JSON only, matching the given schema.
user: |-
  Target: {{ target_name }}{% if part %} (the {{ part }} of the {{ object_name }}){% endif %}
  Object description: {{ description }}
  {%- if part %}
  Part description: {{ part_description }}
  Other parts of this object: {{ other_parts | join(", ") if other_parts else "none" }}
  {%- endif %}
  Other objects that may be on the table: {{ distractors | join(", ") }}

  Write exactly 5 indirect questions that refer to the {{ "part's" if part else "object's" }} function or
  design, and exactly 5 indirect instructions that describe an action involving it or its use in a task.
  Rules:
  - Never use these words or their plurals: {{ banned | join(", ") }}.
  - Each text must point to this target only, not to any of the other objects{% if part %} or to another part{% endif %}.
  {%- if part %}
  - Make clear which part the robot should hold, by its function or shape, without naming it.
  {%- endif %}
  - Questions end with "?"; instructions do not. Each text is one sentence of 5 to 25 words.
  - Be specific, relevant and direct for a grasping task; vary the wording.
  Answer as {"questions": [5 strings], "instructions": [5 strings]}.
