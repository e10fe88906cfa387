"""The env set up for other frameworks, one small module each (docs/integrations.md).

``apf_marl.integrations.torchrl`` (the ``torchrl`` extra) and ``apf_marl.integrations.sb3`` (the
``rl`` extra).  Each imports its framework only when used, so ``import apf_marl`` stays light.
"""
