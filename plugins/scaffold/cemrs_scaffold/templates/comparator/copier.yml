# A comparator for cemrs: the factors in which two solutions differ. `cemrs new-plugin
# comparator NAME [DIR]` renders it; `copier copy` does too. Only *.jinja files are rendered.
_min_copier_version: "9.0.0"

name:
  type: str
  help: "The comparator's name (--comparator NAME): lower-case letters, digits and _, starting with a letter"
  validator: >-
    {% if not (name[:1].isalpha() and name.isidentifier() and name == name.lower()) %}
    use lower-case letters, digits and _, starting with a letter
    {% endif %}

description:
  type: str
  help: One line on what the comparator compares
  default: "teams, makespan, task and robot times, and the distance each robot travels"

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
  default: "{{ name.title().replace('_', '') }}Comparator"
  when: false
