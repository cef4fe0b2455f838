# A critical-factor filter for cemrs: which factors an answer rests on. `cemrs new-plugin
# filter NAME [DIR]` renders it; `copier copy` does too. Only *.jinja files are rendered.
_min_copier_version: "9.0.0"

name:
  type: str
  help: "The filter's name (--filter NAME): lower-case letters, digits and _, starting with a letter"
  validator: >-
    {% if not (name[:1].isalpha() and name.isidentifier() and name == name.lower()) %}
    use lower-case letters, digits and _, starting with a letter
    {% endif %}

description:
  type: str
  help: One line on which factors the filter marks critical
  default: "a time is critical beyond Z and by a minute or more; a team change always"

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
  default: "{{ name.title().replace('_', '') }}Filter"
  when: false
