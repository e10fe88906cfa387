"""The bundled scenario files (``*.yaml``), installed as the package ``apf_marl.envs`` (see pyproject.toml)."""
