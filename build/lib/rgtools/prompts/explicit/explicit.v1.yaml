# Explicit instructions: they name the target. Rendered per target by `rgtools instructions assemble`
# (and `rgtools instructions explicit`). Variables: name (the object's catalog name), part.
# `split: test` templates are held out of training (the paper tests on unseen instructions).
id: explicit
version: 1
object:
  - {kind: instruction, template: "Pick up the {{ name }}."}
  - {kind: instruction, template: "Grasp the {{ name }}."}
  - {kind: instruction, template: "Hand me the {{ name }}."}
  - {kind: question, template: "Can you get the {{ name }} for me?"}
  - {kind: question, template: "Could you pass me the {{ name }}?"}
  - {kind: instruction, template: "Please bring me the {{ name }}.", split: test}
  - {kind: question, template: "Would you grab the {{ name }}?", split: test}
part:
  - {kind: instruction, template: "Grasp the {{ part }} of the {{ name }}."}
  - {kind: instruction, template: "Pick up the {{ name }} by its {{ part }}."}
  - {kind: instruction, template: "Hold the {{ name }} at the {{ part }}."}
  - {kind: question, template: "Can you grab the {{ name }} by the {{ part }}?"}
  - {kind: question, template: "Could you take hold of the {{ part }} of the {{ name }}?"}
  - {kind: instruction, template: "Please lift the {{ name }} by the {{ part }}.", split: test}
  - {kind: question, template: "Would you grip the {{ name }} by its {{ part }}?", split: test}
