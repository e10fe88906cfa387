"""The bundled controller and training configs (``*.yaml``), installed as the package ``apf_marl.configs``."""
