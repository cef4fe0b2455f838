"""cemrs core: the models, rules, planner kit and plugin machinery of cemrs, and its command line.

Two doors lead in, and nothing else of the core is a stable name:

- ``cemrs_core.plugin``, for providers (planners, explainers, comparators, filters, template
  packs, scenario readers, operators): hooks, descriptors, protocols, models, domain rules
  and the planner kit.
- ``cemrs_core.app``, for applications that drive plugins (the CLI, the study, the console):
  the plugin manager and pipeline, the diagnosis, the operator trial and its scores, the JSON
  documents and the command context.

The sub-packages are layers, each importing only those below it (an import-linter contract
holds them to it): ``base`` < ``space`` < ``model`` < ``kit`` and ``scenarios`` < ``plugin``
< ``app`` < ``cli`` and ``testing``. ``docs/architecture.md`` draws the map.
"""

__version__ = "0.1.0"
