# The documentation site: `make docs` (mkdocs build --strict) writes it into site/.
site_name: cemrs
site_description: Contrastive explanations of multi-robot plans (CE-MRS)
docs_dir: docs

theme:
  name: material
  features:
    - content.code.copy
    - navigation.sections

nav:
  - Home: index.md
  - User guide:
      - user-guide.md
      - scenario-format.md
      - import-itags.md
      - console.md
  - Explainers and planners:
      - explainer-cemrs.md
      - explainer-cmaoe.md
      - planner-itags.md
      - planner-exact.md
  - Plugin authors:
      - plugins.md
      - architecture.md
      - write-a-planner.md
      - new-plugin.md
      - template-packs.md
      - Example planner: examples/planner_greedy/index.md
      - Example template pack: examples/templates_de/index.md
  - Studies:
      - study.md
      - operators.md
      - generate.md
      - bench.md
  - Reference:
      - reference/problem.md
      - reference/json.md
      - reference/cli.md
      - reference/api.md
  - Glossary: glossary.md

# Packages the tests build and install from docs/examples are not documentation.
exclude_docs: |
  examples/*/build/
  examples/**/*.egg-info/
  examples/**/__pycache__/

validation:
  omitted_files: warn
  absolute_links: warn
  unrecognized_links: warn
  anchors: warn
  not_found: warn

markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences

# Generates a page for each example package under docs/examples/ (see the module).
hooks:
  - mkdocs_hooks.py

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: sphinx
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            show_signature_annotations: true
            separate_signature: true
            members_order: source
            merge_init_into_class: true
            show_if_no_docstring: true
            filters: ["!^_", "!^model_config$"]
            heading_level: 3
