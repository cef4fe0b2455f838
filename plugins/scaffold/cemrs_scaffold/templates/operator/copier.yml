# A simulated operator for cemrs's study. `cemrs new-plugin operator NAME [DIR]` renders it;
# `copier copy` does too. Only *.jinja files are rendered.
_min_copier_version: "9.0.0"

name:
  type: str
  help: "The operator's name (cemrs study --operator NAME): lower-case letters, digits and _, starting with a letter"
  validator: >-
    {% if not (name[:1].isalpha() and name.isidentifier() and name == name.lower()) %}
    use lower-case letters, digits and _, starting with a letter
    {% endif %}

description:
  type: str
  help: One line on how the operator checks a problem description
  default: "asks why S's teams are not the ones it expects, and repairs every wrong value it is shown"

core_version:
  type: str
  help: The cemrs-core version the skeleton is written against
  default: "0.1.0"
  when: false

package:
  type: str
  default: "cemrs_{{ name }}"
  when: false

distribution:
  type: str
  default: "cemrs-{{ name | replace('_', '-') }}"
  when: false

class_name:
  type: str
  default: "{{ name.title().replace('_', '') }}Operator"
  when: false

options_name:
  type: str
  default: "{{ name.title().replace('_', '') }}Options"
  when: false
