# One virtualenv, made from nothing; `make demo` and `make test` do everything.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test bench baselines rl-baselines clean install

$(STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -c constraints.txt -e '.[dev]'
	$(BIN)/python -m apf_marl.warm_up
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/python -m apf_marl.demo

test: $(STAMP)
	$(BIN)/python -m pytest

# The 300-field Monte Carlo of seed 000 §3.5 (about 17 minutes on 2 cores; resumable).
baselines: $(STAMP)
	$(BIN)/apf-marl eval --controllers t_apf,negotiated_apf,a_apf,b_apf --scenario monte_carlo_5km \
		--episodes 300 --seed 0 --workers 2 --out baselines/monte_carlo_5km --resume

# PPO and residual PPO on the Monte Carlo fields (skipped where baselines/rl holds a model;
# `rm -r baselines/rl/*_mc5km` retrains), then scored on 50 held-out fields beside the APFs
# (baselines/rl/README.md; about 40 minutes on 2 cores from scratch).
RL := baselines/rl
rl-baselines: $(STAMP)
	test -f $(RL)/residual_mc5km/model.zip || $(BIN)/apf-marl train --config configs/residual_mc5km.yaml \
		--out $(RL)/residual_mc5km $$(test -d $(RL)/residual_mc5km/checkpoints && echo --resume)
	test -f $(RL)/ppo_mc5km/model.zip || $(BIN)/apf-marl train --config configs/ppo_mc5km.yaml \
		--out $(RL)/ppo_mc5km $$(test -d $(RL)/ppo_mc5km/checkpoints && echo --resume)
	$(BIN)/apf-marl eval --controllers t_apf,negotiated_apf,ppo:$(RL)/ppo_mc5km/model.zip,residual:$(RL)/residual_mc5km/model.zip \
		--scenario monte_carlo_5km --episodes 50 --seed 0 --workers 2 --out $(RL)/eval_50_fields --resume
	$(BIN)/python -c "from apf_marl import plots; plots.learning_curves({'ppo': '$(RL)/ppo_mc5km', 'residual ppo': '$(RL)/residual_mc5km'}, '$(RL)/learning_curves.png')"

bench: $(STAMP)
	$(BIN)/python benchmarks/step_throughput.py

clean:
	rm -rf $(VENV) build *.egg-info
