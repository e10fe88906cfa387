# One virtualenv, made from nothing; `make demo` and `make test` do everything.
PYTHON ?= python3
VENV   ?= .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: demo test test-rllib test-benchmarl fuzz bench baselines baselines-link baselines-papers baselines-report rl-baselines clean install

$(STAMP): pyproject.toml constraints.txt
	@# Debian's Chromium for the HTML replay's browser test (tests/test_replay.py), where it can be installed
	@command -v chromium >/dev/null 2>&1 || { [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1 && \
		{ apt-get install -y -q chromium >/dev/null 2>&1 || { apt-get update -q >/dev/null 2>&1 && \
		apt-get install -y -q chromium >/dev/null 2>&1; }; }; } || \
		echo "chromium could not be installed: the replay's browser test will be skipped"
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -c constraints.txt -e '.[dev]'
	$(BIN)/python -m apf_marl.warm_up
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/python -m apf_marl.demo

# every core (pytest-xdist): the tests are independent and seeded, so the split changes no result
test: $(STAMP)
	$(BIN)/python -m pytest -n auto

# RLlib pins an older Gymnasium, so its tests run in their own venv (CI runs them after `make test`).
RLLIB_VENV := .venv-rllib
RLLIB_STAMP := $(RLLIB_VENV)/.installed
$(RLLIB_STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(RLLIB_VENV)
	$(RLLIB_VENV)/bin/pip install --quiet --upgrade pip
	$(RLLIB_VENV)/bin/pip install --quiet "ray[rllib]==2.61.0" torch==2.13.0 pytest -e .
	touch $(RLLIB_STAMP)

test-rllib: $(RLLIB_STAMP)
	$(RLLIB_VENV)/bin/python -m pytest -p no:cacheprovider tests/rllib

# BenchMARL pins an older TorchRL, so its tests run in their own venv too (CI runs them after RLlib's).
BENCHMARL_VENV := .venv-benchmarl
BENCHMARL_STAMP := $(BENCHMARL_VENV)/.installed
$(BENCHMARL_STAMP): pyproject.toml constraints.txt
	$(PYTHON) -m venv $(BENCHMARL_VENV)
	$(BENCHMARL_VENV)/bin/pip install --quiet --upgrade pip
	$(BENCHMARL_VENV)/bin/pip install --quiet "benchmarl==1.5.2" "torchrl==0.11.1" torch==2.13.0 pytest -e .
	touch $(BENCHMARL_STAMP)

test-benchmarl: $(BENCHMARL_STAMP)
	$(BENCHMARL_VENV)/bin/python -m pytest -p no:cacheprovider tests/with_benchmarl

# The property tests with 2,000 random and mutated scenario specs (a fixed seed: reproducible).
fuzz: $(STAMP)
	HYPOTHESIS_PROFILE=fuzz $(BIN)/python -m pytest tests/test_properties.py

# The benchmark tables of baselines/README.md (docs/scenarios.md: development and test fields):
# about 65 minutes on 2 cores from nothing (the 300 test fields 10 min, the N = 8 swarm 7 min).
# Each run resumes where it stopped; `make baselines-report` rewrites the README from the CSVs.
EVAL := $(BIN)/apf-marl eval --workers 2 --resume
APFS := t_apf,negotiated_apf,a_apf,b_apf,im_apf
NEG  := negotiated_apf
ABLATIONS := $(NEG),$(NEG)[safety_margin=0],$(NEG)[prediction_speed=0],$(NEG)[stall_distance=0],$(NEG)[scan_retries=0],$(NEG)[turn_memory=0],$(NEG)[heading_time_constant=0,speed_time_constant=0],t_apf[heading_time_constant=0,speed_time_constant=0],a_apf[heading_time_constant=0,speed_time_constant=0],b_apf[heading_time_constant=0,speed_time_constant=0],a_apf[waypoint_bounds_check=0],b_apf[waypoint_bounds_check=0],im_apf,im_apf[tangent_sub_target=0],im_apf[clear_way_check=0],im_apf[heading_time_constant=0,speed_time_constant=0],im_apf[waypoint_bounds_check=0],im_apf[first_on_the_way=0],im_apf[goal_circle_shrink=0],im_apf[sub_target_gain_scaled=0]
SWARM_ABLATIONS := $(NEG),$(NEG)[announce_plans=0],$(NEG)[direct_in_uav_conflict=0]
SENSITIVITY := t_apf,t_apf[length_scale=50],t_apf[length_scale=200],t_apf[force_saturation=0.25],t_apf[force_saturation=1],$(NEG),$(NEG)[length_scale=50],$(NEG)[length_scale=200],$(NEG)[force_saturation=0.25],$(NEG)[force_saturation=1]
B := baselines
baselines: $(STAMP)
	$(EVAL) --controllers $(APFS) --scenario monte_carlo_5km --episodes 300 --split test --out $(B)/monte_carlo_5km_test
	$(EVAL) --controllers $(APFS) --scenario monte_carlo_5km_swarm --set generator.n_uavs=8 --episodes 100 --split test --out $(B)/swarm_8 --no-plots
	$(EVAL) --controllers '$(ABLATIONS)' --scenario monte_carlo_5km --episodes 300 --split test --out $(B)/ablations --no-plots
	$(EVAL) --controllers $(APFS) --scenario monte_carlo_5km_swarm --set generator.n_uavs=4 --episodes 100 --split test --out $(B)/swarm_4 --no-plots
	$(EVAL) --controllers '$(SWARM_ABLATIONS)' --scenario monte_carlo_5km_swarm --set generator.n_uavs=8 --episodes 100 --split test --out $(B)/swarm_ablations --no-plots
	$(EVAL) --controllers '$(SENSITIVITY)' --scenario monte_carlo_5km --episodes 60 --split development --out $(B)/sensitivity --no-plots
	$(EVAL) --controllers $(APFS) --scenario monte_carlo_5km_v2 --episodes 300 --split test --out $(B)/monte_carlo_5km_v2 --no-plots
	$(EVAL) --controllers $(APFS) --scenario monte_carlo_5km_swarm --set generator.n_uavs=16 --episodes 100 --split test --out $(B)/swarm_16 --no-plots
	$(MAKE) baselines-papers
	$(MAKE) baselines-report

# The degraded-link sweep (N = 8 and 16 swarms, 20 test fields per cell, delay x loss): about
# 2 hours on 2 cores; each cell resumes. Its tables and heat maps go into baselines/README.md.
LINK_NS := 8 16
LINK_DELAYS := 0.1 0.5 1.0 2.0
LINK_DROPS := 0.0 0.3 0.5 0.8
baselines-link: $(STAMP)
	for n in $(LINK_NS); do for d in $(LINK_DELAYS); do for p in $(LINK_DROPS); do \
		$(EVAL) --controllers $(APFS) --scenario monte_carlo_5km_swarm --set generator.n_uavs=$$n \
			--set link.delay=$$d --set link.drop=$$p --set link.max_age=$$(python3 -c "print(max(5.0, 2 * $$d))") \
			--episodes 20 --split test --out $(B)/degraded_link/n$${n}_delay$${d}_drop$${p} --no-plots || exit 1; \
	done; done; done
	$(MAKE) baselines-report

# Seeds 001-004's scenario tables (baselines/seed00X; about 10 minutes, seed 001's 50-field runs resume).
baselines-papers: $(STAMP)
	$(BIN)/python -m apf_marl.paper_tables seed003 $(B)/seed003
	$(BIN)/python -m apf_marl.paper_tables seed002 $(B)/seed002
	$(BIN)/python -m apf_marl.paper_tables seed001 $(B)/seed001
	$(BIN)/python -m apf_marl.paper_tables seed004 $(B)/seed004

baselines-report: $(STAMP)
	$(BIN)/python -m apf_marl.baselines_report $(B)

# The learned baselines of baselines/rl/README.md (docs/training.md).
RL := baselines/rl
# PPO from scratch, three training seeds (one thread each, as they were trained: torch's sums
# depend on its thread count; a seed whose model.zip is committed is not retrained): 2 M
# agent-steps (kept as ppo_mc5km_2m_seedS), then resumed to 5 M; both scored on the 300 test
# fields, then the README. About 8 + 12 minutes a seed on 2 cores.
RL_SEEDS := 0 1 2
comma := ,
space := $(subst ,, )
RL_THREADS := OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 NUMBA_NUM_THREADS=1
RL_TRAIN := $(RL_THREADS) $(BIN)/apf-marl train --config configs/ppo_mc5km.yaml
SWARM_RUNS := ppo_swarm_mc5km ppo_swarm_mc5km_rays
SURFACE_RUNS := ppo_mc5km_rays ppo_mc5km_rays_geodesic
RAYS_STEPS := 500000 1000000 1500000 2000000
checkpoints_at = $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),$(foreach k,$(2),ppo:$(RL)/$(1)_seed$(s)/checkpoints/model_$(k)_steps.zip)))
checkpoints_of = $(call checkpoints_at,$(1),$(RAYS_STEPS))
G4M := ppo_mc5km_rays_geodesic_4m
G4M_STEPS := 2000000 2500000 3000000 3500000 4000000
rl-baselines: $(STAMP)
	for s in $(RL_SEEDS); do test -f $(RL)/ppo_mc5km_seed$$s/model.zip || { \
		$(RL_TRAIN) --seed $$s --timesteps 2000000 --out $(RL)/ppo_mc5km_seed$$s \
			$$(test -d $(RL)/ppo_mc5km_seed$$s/checkpoints && echo --resume) && \
		rm -rf $(RL)/ppo_mc5km_2m_seed$$s && cp -r $(RL)/ppo_mc5km_seed$$s $(RL)/ppo_mc5km_2m_seed$$s && \
		$(RL_TRAIN) --seed $$s --timesteps 5000000 --out $(RL)/ppo_mc5km_seed$$s --resume; } || exit 1; done
	for run in ppo_mc5km_2m ppo_mc5km; do $(BIN)/apf-marl eval \
		--controllers $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),ppo:$(RL)/$${run}_seed$(s)/model.zip)) \
		--scenario monte_carlo_5km --episodes 300 --split test --workers 2 --out $(RL)/$${run}_test --resume \
		--no-plots || exit 1; done
	@# the swarm policies (raw slots, then with the surface block): trained on 8 UAVs, scored on 100
	@# test fields at N = 8, 4 and 16
	for run in $(SWARM_RUNS); do for s in $(RL_SEEDS); do test -f $(RL)/$${run}_seed$$s/model.zip || \
		$(RL_THREADS) $(BIN)/apf-marl train --config configs/$$run.yaml --seed $$s --out $(RL)/$${run}_seed$$s \
			$$(test -d $(RL)/$${run}_seed$$s/checkpoints && echo --resume) || exit 1; done; \
	for n in 8 4 16; do $(BIN)/apf-marl eval \
		--controllers $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),ppo:$(RL)/$${run}_seed$(s)/model.zip)) \
		--scenario monte_carlo_5km_swarm --set generator.n_uavs=$$n --episodes 100 --split test --workers 2 \
		--out $(RL)/$${run}_test_n$$n --resume --no-plots || exit 1; done; done
	@# residual PPO on the negotiated APF for swarms (N = 8)
	for s in $(RL_SEEDS); do test -f $(RL)/residual_swarm_mc5km_seed$$s/model.zip || \
		$(RL_THREADS) $(BIN)/apf-marl train --config configs/residual_swarm_mc5km.yaml --seed $$s \
			--out $(RL)/residual_swarm_mc5km_seed$$s $$(test -d $(RL)/residual_swarm_mc5km_seed$$s/checkpoints && echo --resume) \
			|| exit 1; done
	$(BIN)/apf-marl eval \
		--controllers $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),residual:$(RL)/residual_swarm_mc5km_seed$(s)/model.zip)) \
		--scenario monte_carlo_5km_swarm --set generator.n_uavs=8 --episodes 100 --split test --workers 2 \
		--out $(RL)/residual_swarm_mc5km_test_n8 --resume --no-plots
	@# PPO from scratch with the bounds and surface blocks (2 M agent-steps a seed), then the same paid
	@# geodesic progress, on the 300 test fields
	for run in $(SURFACE_RUNS); do for s in $(RL_SEEDS); do test -f $(RL)/$${run}_seed$$s/model.zip || \
		$(RL_THREADS) $(BIN)/apf-marl train --config configs/$$run.yaml --seed $$s --out $(RL)/$${run}_seed$$s \
			$$(test -d $(RL)/$${run}_seed$$s/checkpoints && echo --resume) || exit 1; done; \
	$(BIN)/apf-marl eval \
		--controllers $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),ppo:$(RL)/$${run}_seed$(s)/model.zip)) \
		--scenario monte_carlo_5km --episodes 300 --split test --workers 2 --out $(RL)/$${run}_test \
		--resume --no-plots || exit 1; done
	@# the same seeds, each at its checkpoint with the most safe successes on 40 development fields
	@# (apf-marl select, docs/training.md), then on the 300 test fields
	$(foreach run,$(SURFACE_RUNS),$(BIN)/apf-marl eval --controllers $(call checkpoints_of,$(run)) \
		--scenario monte_carlo_5km --episodes 40 --split development --workers 2 \
		--out $(RL)/$(run)_dev$(if $(filter ppo_mc5km_rays,$(run)),,/checkpoints) --resume --no-plots && \
		for s in $(RL_SEEDS); do $(BIN)/apf-marl select --run $(RL)/$(run)_seed$$s --checkpoints-only \
		--development $(RL)/$(run)_dev$(if $(filter ppo_mc5km_rays,$(run)),,/checkpoints) --out $(RL)/$(run)_devsel_seed$$s \
		|| exit 1; done && \
	$(BIN)/apf-marl eval \
		--controllers $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),ppo:$(RL)/$(run)_devsel_seed$(s)/model.zip)) \
		--scenario monte_carlo_5km --episodes 300 --split test --workers 2 --out $(RL)/$(run)_devsel_test \
		--resume --no-plots || exit 1;)
	@# the geodesic runs resumed from their 2 M checkpoint to 4 M agent-steps (the run folders'
	@# train_config.yaml and logs/ are committed), every checkpoint from 2 M on the development
	@# fields, the kept ones on the test fields
	for s in $(RL_SEEDS); do test -f $(RL)/$(G4M)_seed$$s/model.zip || { mkdir -p $(RL)/$(G4M)_seed$$s/checkpoints && \
		{ test -f $(RL)/$(G4M)_seed$$s/checkpoints/model_2000000_steps.zip || \
			cp $(RL)/ppo_mc5km_rays_geodesic_seed$$s/checkpoints/model_2000000_steps.zip $(RL)/$(G4M)_seed$$s/checkpoints/; } && \
		$(RL_THREADS) $(BIN)/apf-marl train --config configs/$(G4M).yaml --seed $$s --out $(RL)/$(G4M)_seed$$s --resume; } \
		|| exit 1; done
	$(BIN)/apf-marl eval --controllers $(call checkpoints_at,$(G4M),$(G4M_STEPS)) --scenario monte_carlo_5km \
		--episodes 40 --split development --workers 2 --out $(RL)/$(G4M)_dev/checkpoints --resume --no-plots
	for s in $(RL_SEEDS); do $(BIN)/apf-marl select --run $(RL)/$(G4M)_seed$$s --checkpoints-only \
		--development $(RL)/$(G4M)_dev/checkpoints --out $(RL)/$(G4M)_devsel_seed$$s || exit 1; done
	$(BIN)/apf-marl eval \
		--controllers $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),ppo:$(RL)/$(G4M)_devsel_seed$(s)/model.zip)) \
		--scenario monte_carlo_5km --episodes 300 --split test --workers 2 --out $(RL)/$(G4M)_devsel_test \
		--resume --no-plots
	$(BIN)/python -m apf_marl.rl_report $(RL)

# The speed comparisons (README: "Many worlds, or one world"); VMAS comes with the bench extra.
bench: $(STAMP)
	$(BIN)/pip install --quiet -c constraints.txt -e '.[bench]'
	$(BIN)/python benchmarks/step_throughput.py
	$(BIN)/python benchmarks/vector_throughput.py
	$(BIN)/python benchmarks/swarm_scaling.py

clean:
	rm -rf $(VENV) build *.egg-info
