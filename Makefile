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

# The learned baselines of baselines/rl/README.md (docs/training.md "Rebuilding the learned
# baselines"). git keeps each run's train_config.yaml and logs/, model.zip of the best seed of a
# method only, and no checkpoints: `reproduce` trains a run again from its own train_config.yaml
# (in baselines/rl/.reproduce/, one thread each, as the runs were trained: torch's sums depend on
# its thread count) when a file an evaluation needs is missing, and compares the weights it gets
# with a committed model.zip. Every evaluation resumes, so committed rows are not flown again.
# The three seeds of a run train side by side. From nothing it is several hours on 2 cores (a
# single-UAV seed of 2 M agent-steps 12-22 minutes, a swarm seed of 3 M up to an hour).
RL := baselines/rl
RL_SEEDS := 0 1 2
comma := ,
space := $(subst ,, )
RL_THREADS := OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 NUMBA_NUM_THREADS=1
REBUILD := $(RL_THREADS) $(BIN)/python -m apf_marl.training.reproduce
SWARM_RUNS := ppo_swarm_mc5km ppo_swarm_mc5km_rays
SURFACE_RUNS := ppo_mc5km_rays ppo_mc5km_rays_geodesic
RAYS_STEPS := 500000 1000000 1500000 2000000
G4M := ppo_mc5km_rays_geodesic_4m
G4M_STEPS := 2000000 2500000 3000000 3500000 4000000
STAGE2 := ppo_mc5km_rays_geodesic_then_clearance3_lrdecay
STAGE_STEPS := 500000 1000000
STAGE3 := ppo_mc5km_rays_geodesic_stage3_clearance10
STAGE4 := ppo_mc5km_rays_geodesic_stage4_clearance30
STAGE5_BUFFER := ppo_mc5km_rays_geodesic_stage5_buffer15
STAGE6_BUFFER := ppo_mc5km_rays_geodesic_stage6_buffer20
STAGE6_TIERS := ppo_mc5km_rays_geodesic_stage6_tiers
STAGE6_MORE := ppo_mc5km_rays_geodesic_stage6_buffer15_more
STAGE7_QUIET := ppo_mc5km_rays_geodesic_stage7_quiet
STAGE7_MORE := ppo_mc5km_rays_geodesic_stage7_more
STAGE8_FIELDS := ppo_mc5km_rays_geodesic_stage8_fields5km
STAGE8_MORE := ppo_mc5km_rays_geodesic_stage8_more
STAGE9_MARGIN := ppo_mc5km_rays_geodesic_stage9_margin20
STAGE9_MORE := ppo_mc5km_rays_geodesic_stage9_more
STAGE10_BOUND := ppo_mc5km_rays_geodesic_stage10_bound
STAGE10_MORE := ppo_mc5km_rays_geodesic_stage10_more
GEODESIC_BOUND := ppo_mc5km_rays_geodesic_bound
GEODESIC_OVERSPEED := ppo_mc5km_rays_geodesic_overspeed
GEODESIC_OVERSPEED_CLIMB := ppo_mc5km_rays_geodesic_overspeed_climb
GEODESIC_OVERSPEED_TIME := ppo_mc5km_rays_geodesic_overspeed_time
SWARM_STAGE2 := ppo_swarm_mc5km_rays_stage2_clearance3
SWARM_STAGE3 := ppo_swarm_mc5km_rays_stage3_separation
SWARM_CLOSING := ppo_swarm_mc5km_rays_stage3_closing
SWARM_N16 := ppo_swarm_mc5km_rays_stage3_n16
SWARM_COURSE := ppo_swarm_mc5km_rays_course
SWARM_RESIDUAL := residual_swarm_mc5km_buffer15
# $(call side_by_side,command using $$s[,seeds]): the command for every seed (RL_SEEDS unless
# given) at once; fails if any fails
side_by_side = pids=; for s in $(or $(2),$(RL_SEEDS)); do $(1) & pids="$$pids $$!"; done; \
	ok=0; for p in $$pids; do wait $$p || ok=1; done; test $$ok = 0
# $(call models_of,run,kind[,seeds]): kind:baselines/rl/<run>_seedS/model.zip for every seed, comma-separated
models_of = $(subst $(space),$(comma),$(foreach s,$(or $(3),$(RL_SEEDS)),$(2):$(RL)/$(1)_seed$(s)/model.zip))
# $(call flown_on,run,channels): every seed's residual flown on those command slots only (speed+turn)
flown_on = $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),residual:$(RL)/$(1)_seed$(s)/model.zip[channels=$(2)]))
# the wider-gate relative speed residual's nine seeds (three runs of one recipe) and its three ensembles
GATE40 := $(RL)/residual_mc5km_speed_relative_gate40
ENSEMBLE_RUNS := $(GATE40)_seed0 $(GATE40)_seed1 $(GATE40)_seed2 $(GATE40)_energy_seed3 $(GATE40)_energy_seed4 \
	$(GATE40)_energy_seed5 $(GATE40)_ensemble_seed6 $(GATE40)_ensemble_seed7 $(GATE40)_ensemble_seed8
ENSEMBLE_SEEDS = $(subst $(space),$(comma),$(foreach r,$(ENSEMBLE_RUNS),residual:$(r)/model.zip))
ensemble_of = residual:$(1)/model.zip[ensemble=$(2)/model.zip+$(3)/model.zip]
ENSEMBLES = $(call ensemble_of,$(GATE40)_seed0,$(GATE40)_seed1,$(GATE40)_seed2)$(comma)$(call \
	ensemble_of,$(GATE40)_energy_seed3,$(GATE40)_energy_seed4,$(GATE40)_energy_seed5)$(comma)$(call \
	ensemble_of,$(GATE40)_ensemble_seed6,$(GATE40)_ensemble_seed7,$(GATE40)_ensemble_seed8)
# PPO from scratch as snapshot ensembles: each seed's fifth, sixth (twin) and seventh (twin) stages' final models
snapshots_of = ppo:$(RL)/$(STAGE7_MORE)_seed$(1)/model.zip[ensemble=$(RL)/$(STAGE6_MORE)_seed$(1)/model.zip+$(RL)/$(STAGE5_BUFFER)_seed$(1)/model.zip]
SNAPSHOTS = $(subst $(space),$(comma),$(foreach s,$(RL_SEEDS),$(call snapshots_of,$(s))))
# the PPO-from-scratch recipe replicated with training seeds 3-5: its stages in training order
REPLICATION := $(RL)/replication
REPLICATED := ppo_mc5km_rays_geodesic ppo_mc5km_rays_geodesic_then_clearance3_lrdecay \
	ppo_mc5km_rays_geodesic_stage3_clearance10 ppo_mc5km_rays_geodesic_stage4_clearance30 \
	ppo_mc5km_rays_geodesic_stage5_buffer15 $(STAGE6_MORE) $(STAGE7_MORE)
# $(call six_seeds,run): a PPO-from-scratch stage's seeds 0-2 and its replication's seeds 3-5
six_seeds = $(call models_of,$(1),ppo)$(comma)$(call models_of,replication/$(1),ppo,3 4 5)
# $(call sampled_six,run): the same six flown with actions sampled from the policy
sampled_six = $(subst $(space),$(comma),$(foreach m,$(subst $(comma),$(space),$(call six_seeds,$(1))),$(m)[deterministic=false]))
# in a recipe over $$s = 0-5, the folder of seed $$s's run: seeds 3-5 are the replication's
seed_folder = $$([ $$s -ge 3 ] && echo $(REPLICATION) || echo $(RL))
# $(call checkpoints_at,run,steps[,seeds]): every seed's checkpoints at those agent-steps
checkpoints_at = $(subst $(space),$(comma),$(foreach s,$(or $(3),$(RL_SEEDS)),$(foreach \
	k,$(2),ppo:$(RL)/$(1)_seed$(s)/checkpoints/model_$(k)_steps.zip)))
# $(call fresh_eval,controllers,master seed,out): T-APF, the negotiated APF and the controllers on
# 300 monte_carlo_5km fields of a master seed that is neither split's
fresh_eval = $(BIN)/apf-marl eval --controllers "t_apf,negotiated_apf,$(1)" --scenario monte_carlo_5km \
	--seed $(2) --episodes 300 --workers 2 --out $(3) --resume --no-plots
# $(call test_eval,controllers,out): the 300 test fields of monte_carlo_5km
test_eval = $(BIN)/apf-marl eval --controllers $(1) --scenario monte_carlo_5km --episodes 300 --split test \
	--workers 2 --out $(2) --resume --no-plots
# $(call swarm_test_eval,controllers,out prefix): the 100 test fields of monte_carlo_5km_swarm at
# N = 8, 4 and 16, into <out prefix>_test_n<N>
swarm_test_eval = for n in 8 4 16; do $(BIN)/apf-marl eval --controllers $(1) \
	--scenario monte_carlo_5km_swarm --set generator.n_uavs=$$n --episodes 100 --split test --workers 2 \
	--out $(2)_test_n$$n --resume --no-plots || exit 1; done
# $(call swarm_dev_eval,controllers,N,out[,fields]): the first 20 (or `fields`) development fields of
# monte_carlo_5km_swarm at N UAVs with the link of every swarm development comparison
swarm_dev_eval = $(BIN)/apf-marl eval --controllers "$(1)" --scenario monte_carlo_5km_swarm \
	--set generator.n_uavs=$(2) --set link.delay=0.1 --set link.drop=0.0 --episodes $(or $(4),20) --split development \
	--workers 2 --out $(3) --resume --no-plots
# $(call dev_eval,controllers,out[,fields]): the first 40 (or `fields`) development fields of monte_carlo_5km
dev_eval = $(BIN)/apf-marl eval --controllers $(1) --scenario monte_carlo_5km --episodes $(or $(3),40) \
	--split development --workers 2 --out $(2) --resume --no-plots
# $(call dev_select_test,run,steps,development folder): every seed's checkpoints at `steps` on the
# 40 development fields, the one `apf-marl select` keeps per seed, the kept ones on the test fields
define dev_select_test
	$(call dev_eval,$(call checkpoints_at,$(1),$(2)),$(3))
	for s in $(RL_SEEDS); do $(BIN)/apf-marl select --run $(RL)/$(1)_seed$$s --checkpoints-only \
		--development $(3) --out $(RL)/$(1)_devsel_seed$$s || exit 1; done
	$(call test_eval,$(call models_of,$(1)_devsel,ppo),$(RL)/$(1)_devsel_test)
endef
# $(call twin_stages,run,twin,development folder,flown): two stages declared with one rule, their
# seeds rebuilt side by side, both on the first 100 development fields, and the one the rule flew
# (`flown`) on the test fields
define twin_stages
	$(call side_by_side,{ $(REBUILD) $(RL)/$(1)_seed$$s && $(REBUILD) $(RL)/$(2)_seed$$s; })
	$(call dev_eval,$(call models_of,$(1),ppo)$(comma)$(call models_of,$(2),ppo),$(3),100)
	$(call test_eval,$(call models_of,$(4),ppo),$(RL)/$(4)_test)
endef
# $(call curriculum_stage,run,development folder): a stage that starts from an earlier one's weights
# (init_from.json): its seeds rebuilt with their checkpoints, then dev_select_test at STAGE_STEPS
define curriculum_stage
	$(call side_by_side,$(REBUILD) $(RL)/$(1)_seed$$s --checkpoints)
	$(call dev_select_test,$(1),$(STAGE_STEPS),$(2))
endef
rl-baselines: $(STAMP)
	@# compile the kernels once before the seeds start side by side (several processes compiling
	@# the same kernels into the numba cache at once have left it unreadable)
	$(BIN)/python -m apf_marl.warm_up
	@# PPO from scratch on the raw slots: 2 M agent-steps (ppo_mc5km_2m), resumed to 5 M (ppo_mc5km)
	$(call side_by_side,{ $(REBUILD) $(RL)/ppo_mc5km_2m_seed$$s --checkpoints && $(REBUILD) $(RL)/ppo_mc5km_seed$$s \
		--start-from $(RL)/ppo_mc5km_2m_seed$$s/checkpoints/model_2000000_steps.zip; })
	$(call test_eval,$(call models_of,ppo_mc5km_2m,ppo),$(RL)/ppo_mc5km_2m_test)
	$(call test_eval,$(call models_of,ppo_mc5km,ppo),$(RL)/ppo_mc5km_test)
	@# the swarm policies (raw slots, then with the surface block): trained on 8 UAVs, scored on 100
	@# test fields at N = 8, 4 and 16
	for run in $(SWARM_RUNS); do { $(call side_by_side,$(REBUILD) $(RL)/$${run}_seed$$s); } || exit 1; \
	$(call swarm_test_eval,$(call models_of,$${run},ppo),$(RL)/$${run}); done
	@# two second stages for the surface-block swarm policy from each seed's 3 M weights
	@# (init_from.json), all on the 20 swarm development fields at N = 8 beside those weights; the
	@# one their rule flew (the dearer charges) on the 100 test fields at N = 8, 4 and 16
	$(call side_by_side,{ $(REBUILD) $(RL)/ppo_swarm_mc5km_rays_stage2_lrdecay_seed$$s && \
		$(REBUILD) $(RL)/$(SWARM_STAGE2)_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,ppo_swarm_mc5km_rays,ppo)$(comma)$(call \
		models_of,ppo_swarm_mc5km_rays_stage2_lrdecay,ppo)$(comma)$(call models_of,$(SWARM_STAGE2),ppo),8,$(RL)/ppo_swarm_mc5km_rays_stage2_dev)
	$(call swarm_test_eval,$(call models_of,$(SWARM_STAGE2),ppo),$(RL)/$(SWARM_STAGE2))
	@# two third stages from each seed's second-stage weights (init_from.json), a step closer than
	@# L_safe to another UAV charged -10 or -30: both on the 20 development fields at N = 8, and with
	@# their start at N = 16;
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_STAGE3)10_seed$$s && $(REBUILD) $(RL)/$(SWARM_STAGE3)30_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,$(SWARM_STAGE3)10,ppo)$(comma)$(call \
		models_of,$(SWARM_STAGE3)30,ppo),8,$(RL)/ppo_swarm_mc5km_rays_stage3_dev_n8)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_STAGE2),ppo)$(comma)$(call models_of,$(SWARM_STAGE3)10,ppo)$(comma)$(call \
		models_of,$(SWARM_STAGE3)30,ppo),16,$(RL)/ppo_swarm_mc5km_rays_stage3_dev_n16)
	@# the one their rule flew (-10: fewer UAV-UAV collisions than the start) on the test fields
	$(call swarm_test_eval,$(call models_of,$(SWARM_STAGE3)10,ppo),$(RL)/$(SWARM_STAGE3)10)
	@# the -10 stage with a charge for a collision course (closing_reward), from the same weights:
	@# both on 60 development fields at N = 16, the new one on the 20 at N = 8 (it did not pass its
	@# rule, so no test fields)
	$(call side_by_side,$(REBUILD) $(RL)/$(SWARM_CLOSING)_seed$$s)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_STAGE3)10,ppo),16,$(RL)/$(SWARM_CLOSING)_dev_n16/separation10,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_CLOSING),ppo),16,$(RL)/$(SWARM_CLOSING)_dev_n16/closing,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_CLOSING),ppo),8,$(RL)/$(SWARM_CLOSING)_dev_n8)
	@# the -10 stage trained on 16-UAV crossings, without and with the closing charge: both on the
	@# same 60 development fields at N = 16 and the 20 at N = 8 (neither passed their rule, so no
	@# test fields)
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_N16)_seed$$s && $(REBUILD) $(RL)/$(SWARM_N16)_closing_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,$(SWARM_N16),ppo)$(comma)$(call \
		models_of,$(SWARM_N16)_closing,ppo),16,$(RL)/$(SWARM_N16)_dev_n16,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_N16),ppo)$(comma)$(call \
		models_of,$(SWARM_N16)_closing,ppo),8,$(RL)/$(SWARM_N16)_dev_n8)
	@# the whole surface-block curriculum again with the collision-course block (course_features):
	@# from scratch, then the second and the -10 third stage; the last on the same 60 development
	@# fields at N = 16 and the 20 at N = 8 (below its rule, so no test fields)
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_COURSE)_seed$$s && $(REBUILD) \
		$(RL)/$(SWARM_COURSE)_stage2_clearance3_seed$$s && $(REBUILD) $(RL)/$(SWARM_COURSE)_stage3_separation10_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)_stage3_separation10,ppo),16,$(RL)/$(SWARM_COURSE)_dev_n16,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)_stage3_separation10,ppo),8,$(RL)/$(SWARM_COURSE)_dev_n8)
	@# two fourth stages from the third (an obstacle inside L_safe charged -10, or 1 M agent-steps more
	@# at the same charges) on the same development fields (neither passed its rule, so no test fields)
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_COURSE)_stage4_clearance10_seed$$s && $(REBUILD) \
		$(RL)/$(SWARM_COURSE)_stage4_more_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)_stage4_clearance10,ppo)$(comma)$(call \
		models_of,$(SWARM_COURSE)_stage4_more,ppo),16,$(RL)/$(SWARM_COURSE)_stage4_dev_n16,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)_stage4_clearance10,ppo)$(comma)$(call \
		models_of,$(SWARM_COURSE)_stage4_more,ppo),8,$(RL)/$(SWARM_COURSE)_stage4_dev_n8)
	@# a check of the N = 8 shortfall, after the rule was applied: the fourth stage with obstacle -10
	@# and -10 without the block on the first 60 development fields at N = 8
	$(call side_by_side,$(REBUILD) $(RL)/$(SWARM_STAGE3)10_seed$$s)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_STAGE3)10,ppo)$(comma)$(call \
		models_of,$(SWARM_COURSE)_stage4_clearance10,ppo),8,$(RL)/$(SWARM_COURSE)_stage4_dev_n8_60,60)
	@# the same curriculum with the block's threat distance at 20 m (course_distance): its third
	@# stage on the same development fields, and, as its rule passed, on the test fields
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_COURSE)20_seed$$s && $(REBUILD) \
		$(RL)/$(SWARM_COURSE)20_stage2_clearance3_seed$$s && $(REBUILD) $(RL)/$(SWARM_COURSE)20_stage3_separation10_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)20_stage3_separation10,ppo),16,$(RL)/$(SWARM_COURSE)20_dev_n16,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)20_stage3_separation10,ppo),8,$(RL)/$(SWARM_COURSE)20_dev_n8)
	$(call swarm_test_eval,$(call models_of,$(SWARM_COURSE)20_stage3_separation10,ppo),$(RL)/$(SWARM_COURSE)20_stage3_separation10)
	@# two fourth stages from it: a 15 m buffer charged (uav.safe_distance of the training scenario),
	@# or 1 M agent-steps more at the same charges; both and the third stage on the first 60
	@# development fields at N = 16 and N = 8
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_COURSE)20_stage4_buffer15_seed$$s && $(REBUILD) \
		$(RL)/$(SWARM_COURSE)20_stage4_more_seed$$s; })
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)20_stage4_buffer15,ppo)$(comma)$(call \
		models_of,$(SWARM_COURSE)20_stage4_more,ppo),16,$(RL)/$(SWARM_COURSE)20_stage4_dev_n16,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)20_stage3_separation10,ppo)$(comma)$(call \
		models_of,$(SWARM_COURSE)20_stage4_buffer15,ppo)$(comma)$(call \
		models_of,$(SWARM_COURSE)20_stage4_more,ppo),8,$(RL)/$(SWARM_COURSE)20_stage4_dev_n8,60)
	@# the one its rule flew (the buffer) on the test fields
	$(call swarm_test_eval,$(call models_of,$(SWARM_COURSE)20_stage4_buffer15,ppo),$(RL)/$(SWARM_COURSE)20_stage4_buffer15)
	@# a fifth from the buffer stage with obstacles charged -10: on the first 60 development fields at N = 8 and 16
	$(call side_by_side,$(REBUILD) $(RL)/$(SWARM_COURSE)20_stage5_clearance10_seed$$s)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)20_stage5_clearance10,ppo),8,$(RL)/$(SWARM_COURSE)20_stage5_clearance10_dev_n8,60)
	$(call swarm_dev_eval,$(call models_of,$(SWARM_COURSE)20_stage5_clearance10,ppo),16,$(RL)/$(SWARM_COURSE)20_stage5_clearance10_dev_n16,60)
	@# MAPPO: the surface-block swarm recipe with a centralised critic, on the 20 development fields
	$(call side_by_side,$(REBUILD) $(RL)/mappo_swarm_mc5km_rays_seed$$s)
	$(call swarm_dev_eval,$(call models_of,mappo_swarm_mc5km_rays,ppo),8,$(RL)/mappo_swarm_mc5km_rays_dev)
	@# the surface-block swarm recipe with the padding slots masked, on the same 20 development fields
	$(call side_by_side,$(REBUILD) $(RL)/ppo_swarm_mc5km_rays_masked_seed$$s)
	$(call swarm_dev_eval,$(call models_of,ppo_swarm_mc5km_rays_masked,ppo),8,$(RL)/ppo_swarm_mc5km_rays_masked_dev)
	@# residual PPO on the negotiated APF for swarms (N = 8)
	$(call side_by_side,$(REBUILD) $(RL)/residual_swarm_mc5km_seed$$s)
	$(BIN)/apf-marl eval --controllers $(call models_of,residual_swarm_mc5km,residual) \
		--scenario monte_carlo_5km_swarm --set generator.n_uavs=8 --episodes 100 --split test --workers 2 \
		--out $(RL)/residual_swarm_mc5km_test_n8 --resume --no-plots
	@# PPO from scratch with the bounds and surface blocks (2 M agent-steps a seed), then the same paid
	@# geodesic progress, on the 300 test fields; then each seed at the checkpoint with the most safe
	@# successes on 40 development fields (apf-marl select, docs/training.md)
	for run in $(SURFACE_RUNS); do { $(call side_by_side,$(REBUILD) $(RL)/$${run}_seed$$s --checkpoints); } || exit 1; done
	$(foreach run,$(SURFACE_RUNS),$(call test_eval,$(call models_of,$(run),ppo),$(RL)/$(run)_test) || exit 1;)
	$(call dev_select_test,ppo_mc5km_rays,$(RAYS_STEPS),$(RL)/ppo_mc5km_rays_dev)
	$(call dev_select_test,ppo_mc5km_rays_geodesic,$(RAYS_STEPS),$(RL)/ppo_mc5km_rays_geodesic_dev/checkpoints)
	@# the geodesic runs resumed from their 2 M checkpoint to 4 M agent-steps; every checkpoint from
	@# 2 M on the development fields, the kept ones on the test fields
	$(call side_by_side,$(REBUILD) $(RL)/$(G4M)_seed$$s --checkpoints \
		--start-from $(RL)/ppo_mc5km_rays_geodesic_seed$$s/checkpoints/model_2000000_steps.zip)
	$(call dev_select_test,$(G4M),$(G4M_STEPS),$(RL)/$(G4M)_dev/checkpoints)
	@# a second stage for the geodesic runs, from their 2 M weights (init_from.json): 1 M agent-steps
	@# with a step inside L_safe charged -3 and the learning rate falling to 0; its checkpoints on
	@# the development fields, the kept ones on the test fields
	$(call curriculum_stage,$(STAGE2),$(RL)/ppo_mc5km_rays_geodesic_then_dev/checkpoints)
	@# a third stage, from the second stage's kept weights: 1 M agent-steps with a step inside L_safe
	@# charged -10 and the learning rate falling from 5e-5 to 0; the same route to the test fields
	$(call curriculum_stage,$(STAGE3),$(RL)/ppo_mc5km_rays_geodesic_stage3_dev/checkpoints)
	@# a fourth, from the third stage's kept weights: the same with a step inside L_safe charged -30
	$(call curriculum_stage,$(STAGE4),$(RL)/ppo_mc5km_rays_geodesic_stage4_dev/checkpoints)
	@# a fifth, from the fourth stage's kept weights, charging a 15 m buffer: its final models and
	@# the fourth stage's kept ones on the first 100 development fields
	$(call side_by_side,$(REBUILD) $(RL)/$(STAGE5_BUFFER)_seed$$s)
	$(call dev_eval,$(call models_of,$(STAGE4)_devsel,ppo)$(comma)$(call models_of,$(STAGE5_BUFFER),ppo),$(RL)/$(STAGE5_BUFFER)_dev,100)
	@# its rule passed (more safe successes there than the fourth stage), so its final models fly the test fields
	$(call test_eval,$(call models_of,$(STAGE5_BUFFER),ppo),$(RL)/$(STAGE5_BUFFER)_test)
	@# a sixth, from the fifth stage's final weights, with a 20 m buffer: its final models on the same
	@# 100 development fields (below its rule, so no test fields)
	$(call side_by_side,$(REBUILD) $(RL)/$(STAGE6_BUFFER)_seed$$s)
	$(call dev_eval,$(call models_of,$(STAGE6_BUFFER),ppo),$(RL)/$(STAGE6_BUFFER)_dev,100)
	@# two more sixth stages from the fifth's final weights, declared with one rule: the 15 m buffer
	@# with a further charge inside L_safe, and its twin without it; the rule flew the twin (278
	@# safe successes against 275; the fifth stage 274)
	$(call twin_stages,$(STAGE6_TIERS),$(STAGE6_MORE),$(RL)/ppo_mc5km_rays_geodesic_stage6_dev,$(STAGE6_MORE))
	@# two seventh stages from the twin's final weights, declared with one rule: quiet exploration
	@# (log sigma reset to -3) and its twin at the sixth stage's own sigma; the rule flew the twin
	@# (286 against the quiet stage's 272 and the sixth stage's 278)
	$(call twin_stages,$(STAGE7_QUIET),$(STAGE7_MORE),$(RL)/ppo_mc5km_rays_geodesic_stage7_dev,$(STAGE7_MORE))
	@# the heading residual with a critic warm-up, on the 40 development fields beside its base
	$(call side_by_side,$(REBUILD) $(RL)/residual_mc5km_heading_warmup_seed$$s)
	$(call dev_eval,negotiated_apf$(comma)$(call models_of,residual_mc5km_heading_warmup,residual),$(RL)/residual_mc5km_heading_warmup_dev)
	@# the heading residual on PPO's raw advantages, on the 40 development fields beside its base
	$(call side_by_side,$(REBUILD) $(RL)/residual_mc5km_heading_raw_seed$$s)
	$(call dev_eval,negotiated_apf$(comma)$(call models_of,residual_mc5km_heading_raw,residual),$(RL)/residual_mc5km_heading_raw_dev)
	@# ... trained 1 M agent-steps more from its final weights, on the same development fields
	$(call side_by_side,$(REBUILD) $(RL)/residual_mc5km_heading_raw_more_seed$$s)
	$(call dev_eval,negotiated_apf$(comma)$(call models_of,residual_mc5km_heading_raw_more,residual),$(RL)/residual_mc5km_heading_raw_more_dev)
	@# the 500 k-step raw heading models on the first 200 development fields (the rule counts fields 40-199)
	$(call dev_eval,negotiated_apf$(comma)$(call models_of,residual_mc5km_heading_raw,residual),$(RL)/residual_mc5km_heading_raw_dev200,200)
	@# the seventh stage re-scored once on 300 fields of master seed 3000, which no rule, selection
	@# or diagnosis read (stages 6 and 7 were declared after earlier stages' test rows)
	$(call fresh_eval,$(call models_of,$(STAGE7_MORE),ppo),3000,$(RL)/$(STAGE7_MORE)_fresh3000)
	@# the whole recipe again with training seeds 3-5, each stage from the weights its init_from.json
	@# names (stages 2-4: the checkpoint apf-marl select kept); the seventh stage on the test fields
	for run in $(REPLICATED); do { $(call side_by_side,$(REBUILD) $(REPLICATION)/$${run}_seed$$s --checkpoints,3 4 5); } \
		|| exit 1; done
	for run in $(wordlist 2,4,$(REPLICATED)); do $(BIN)/apf-marl eval --controllers $(call \
		checkpoints_at,replication/$${run},$(STAGE_STEPS),3 4 5) \
		--scenario monte_carlo_5km --episodes 40 --split development --workers 2 \
		--out $(REPLICATION)/$${run}_dev/checkpoints --resume --no-plots || exit 1; done
	$(call test_eval,$(call models_of,replication/$(STAGE7_MORE),ppo,3 4 5),$(RL)/$(STAGE7_MORE)_replication_test)
	@# the three stages at one reward flown as one snapshot ensemble a seed, and each snapshot alone,
	@# on development fields 520-679 (below its rule: no test fields)
	$(BIN)/apf-marl eval --controllers "negotiated_apf,$(SNAPSHOTS),$(call models_of,$(STAGE7_MORE),ppo),$(call \
		models_of,$(STAGE6_MORE),ppo),$(call models_of,$(STAGE5_BUFFER),ppo)" --scenario monte_carlo_5km \
		--split development --first-episode 520 --episodes 160 --workers 2 \
		--out $(RL)/ppo_mc5km_rays_geodesic_snapshots_dev --resume --no-plots
	@# the six seeds' seventh stages on development fields 680-839 (where seed 5's bounds exits were traced)
	$(BIN)/apf-marl eval --controllers $(call six_seeds,$(STAGE7_MORE)) --scenario monte_carlo_5km \
		--split development --first-episode 680 --episodes 160 --workers 2 \
		--out $(RL)/ppo_mc5km_rays_geodesic_stage7_six_seeds_dev --resume --no-plots
	@# an eighth stage on monte_carlo_5km's own training fields and its twin on the 2 km fields, for
	@# the six seeds, declared with one rule; both and the seventh stage on development fields 840-999
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(STAGE8_FIELDS)_seed$$s && \
		$(REBUILD) $$d/$(STAGE8_MORE)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(STAGE7_MORE)),$(call six_seeds,$(STAGE8_FIELDS)),$(call \
		six_seeds,$(STAGE8_MORE))" --scenario monte_carlo_5km --split development --first-episode 840 \
		--episodes 160 --workers 2 --out $(RL)/ppo_mc5km_rays_geodesic_stage8_dev --resume --no-plots
	@# by its rule the fields5km stage flew the test fields, and 300 fields of master seed 4000
	$(call test_eval,"$(call six_seeds,$(STAGE8_FIELDS))",$(RL)/$(STAGE8_FIELDS)_test)
	$(call fresh_eval,$(call six_seeds,$(STAGE8_FIELDS)),4000,$(RL)/$(STAGE8_FIELDS)_fresh4000)
	@# a ninth stage whose geodesic progress keeps 20 m from the obstacles and its twin (10 m), both
	@# on the 5 km training fields, for the six seeds, declared with one rule; both and the eighth
	@# stage on development fields 1000-1159
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(STAGE9_MARGIN)_seed$$s && \
		$(REBUILD) $$d/$(STAGE9_MORE)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(STAGE8_FIELDS)),$(call six_seeds,$(STAGE9_MARGIN)),$(call \
		six_seeds,$(STAGE9_MORE))" --scenario monte_carlo_5km --split development --first-episode 1000 \
		--episodes 160 --workers 2 --out $(RL)/ppo_mc5km_rays_geodesic_stage9_dev --resume --no-plots
	@# by its rule the twin flew the test fields, and 300 fields of master seed 5000
	$(call test_eval,"$(call six_seeds,$(STAGE9_MORE))",$(RL)/$(STAGE9_MORE)_test)
	$(call fresh_eval,$(call six_seeds,$(STAGE9_MORE)),5000,$(RL)/$(STAGE9_MORE)_fresh5000)
	@# a tenth stage that charges the mean action beyond ±1.1 (bound_loss) and its twin, both on the
	@# 5 km training fields, for the six seeds, declared with one rule; both and the ninth stage on
	@# development fields 1160-1319
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(STAGE10_BOUND)_seed$$s && \
		$(REBUILD) $$d/$(STAGE10_MORE)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(STAGE9_MORE)),$(call six_seeds,$(STAGE10_BOUND)),$(call \
		six_seeds,$(STAGE10_MORE))" --scenario monte_carlo_5km --split development --first-episode 1160 \
		--episodes 160 --workers 2 --out $(RL)/ppo_mc5km_rays_geodesic_stage10_dev --resume --no-plots
	@# the geodesic recipe from scratch with the bound loss from its first update, six seeds, declared
	@# with its rule; it and its ablation (the plain geodesic recipe's six seeds) on development fields 1320-1399
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(GEODESIC_BOUND)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(GEODESIC_BOUND)),$(call six_seeds,ppo_mc5km_rays_geodesic)" \
		--scenario monte_carlo_5km --split development --first-episode 1320 --episodes 80 --workers 2 \
		--out $(RL)/ppo_mc5km_rays_geodesic_bound_dev --resume --no-plots
	@# by its rule it flew the test fields, beside its ablation's replication seeds (seeds 0-2 flew them before)
	$(call test_eval,"$(call six_seeds,$(GEODESIC_BOUND))",$(RL)/$(GEODESIC_BOUND)_test)
	$(call test_eval,"$(call models_of,replication/ppo_mc5km_rays_geodesic,ppo,3 4 5)",$(RL)/ppo_mc5km_rays_geodesic_replication_test)
	@# the geodesic recipe from scratch charged for flying faster than its tightest turn fits in the
	@# clearance (rewards.overspeed), six seeds, declared with its rule: its six on development fields
	@# 1320-1399, where its ablation's six flew in ppo_mc5km_rays_geodesic_bound_dev
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(GEODESIC_OVERSPEED)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(GEODESIC_OVERSPEED))" \
		--scenario monte_carlo_5km --split development --first-episode 1320 --episodes 80 --workers 2 \
		--out $(RL)/$(GEODESIC_OVERSPEED)_dev --resume --no-plots
	@# by its rule (378 against 301 safe of 480) it flew the test fields (the ablation's six flew them before)
	$(call test_eval,"$(call six_seeds,$(GEODESIC_OVERSPEED))",$(RL)/$(GEODESIC_OVERSPEED)_test)
	@# the same with the climb bound on its geodesic progress, six seeds, declared with its rule:
	@# its six on development fields 1320-1399, against the overspeed recipe's rows there
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(GEODESIC_OVERSPEED_CLIMB)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(GEODESIC_OVERSPEED_CLIMB))" \
		--scenario monte_carlo_5km --split development --first-episode 1320 --episodes 80 --workers 2 \
		--out $(RL)/$(GEODESIC_OVERSPEED_CLIMB)_dev --resume --no-plots
	@# the overspeed recipe with a cost of time (rewards.time), six seeds, declared with its rule:
	@# its six and the overspeed recipe's six on development fields 1400-1479
	$(call side_by_side,{ d=$(seed_folder); $(REBUILD) $$d/$(GEODESIC_OVERSPEED_TIME)_seed$$s; },0 1 2 3 4 5)
	$(BIN)/apf-marl eval --controllers "$(call six_seeds,$(GEODESIC_OVERSPEED_TIME)),$(call six_seeds,$(GEODESIC_OVERSPEED))" \
		--scenario monte_carlo_5km --split development --first-episode 1400 --episodes 80 --workers 2 \
		--out $(RL)/$(GEODESIC_OVERSPEED_TIME)_dev --resume --no-plots
	@# the overspeed recipe's six flown with sampled actions, a probe declared with its rule, on the same fields
	$(BIN)/apf-marl eval --controllers "$(call sampled_six,$(GEODESIC_OVERSPEED))" \
		--scenario monte_carlo_5km --split development --first-episode 1400 --episodes 80 --workers 2 \
		--out $(RL)/$(GEODESIC_OVERSPEED)_sampled_dev --resume --no-plots
	@# by its rule (415 against 377 safe of 480) the sampled flight flew the test fields
	$(call test_eval,"$(call sampled_six,$(GEODESIC_OVERSPEED))",$(RL)/$(GEODESIC_OVERSPEED)_sampled_test)
	@# both flights of the overspeed recipe re-scored on 300 fields of master seed 6000 (its recipe's next
	@# step was chosen with the test rows' failure counts in view)
	$(call fresh_eval,$(call six_seeds,$(GEODESIC_OVERSPEED))$(comma)$(call sampled_six,$(GEODESIC_OVERSPEED)),6000,$(RL)/$(GEODESIC_OVERSPEED)_fresh6000)
	@# the ninth stage's shipped seed flown both ways on the same development fields (a probe of one seed)
	$(BIN)/apf-marl eval --controllers "ppo:$(REPLICATION)/$(STAGE9_MORE)_seed4/model.zip,ppo:$(REPLICATION)/$(STAGE9_MORE)_seed4/model.zip[deterministic=false]" \
		--scenario monte_carlo_5km --split development --first-episode 1400 --episodes 80 --workers 2 \
		--out $(RL)/$(STAGE9_MORE)_sampled_dev --resume --no-plots
	@# two swarm residual recipes aimed at the negotiated APF's obstacle clearance, declared with one
	@# rule: both and their base on the first 60 swarm development fields at N = 8
	$(call side_by_side,{ $(REBUILD) $(RL)/$(SWARM_RESIDUAL)_seed$$s && $(REBUILD) $(RL)/$(SWARM_RESIDUAL)_quiet_seed$$s; })
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call models_of,$(SWARM_RESIDUAL),residual)$(comma)$(call \
		models_of,$(SWARM_RESIDUAL)_quiet,residual),8,$(RL)/$(SWARM_RESIDUAL)_dev,60)
	@# three more, declared after the first ones trained: a critic warm-up, padding masked, the climb slot left to the base
	for v in warmup masked speed_turn; do { $(call side_by_side,$(REBUILD) $(RL)/$(SWARM_RESIDUAL)_$${v}_seed$$s); } || exit 1; \
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call models_of,$(SWARM_RESIDUAL)_$${v},residual),8,$(RL)/$(SWARM_RESIDUAL)_$${v}_dev,60) \
		|| exit 1; done
	@# the four recipes trained on [v, ω, μ], flown with the climb residual ignored (a probe, declared with its rule)
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call flown_on,$(SWARM_RESIDUAL),speed+turn)$(comma)$(call \
		flown_on,$(SWARM_RESIDUAL)_quiet,speed+turn)$(comma)$(call flown_on,$(SWARM_RESIDUAL)_warmup,speed+turn)$(comma)$(call \
		flown_on,$(SWARM_RESIDUAL)_masked,speed+turn),8,$(RL)/$(SWARM_RESIDUAL)_flown_speed_turn_dev,60)
	@# two recipes with an L1 charge on the residual's output (-0.1, -0.02), declared with one rule
	for v in charge10 charge02; do { $(call side_by_side,$(REBUILD) $(RL)/$(SWARM_RESIDUAL)_$${v}_seed$$s); } || exit 1; done
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call models_of,$(SWARM_RESIDUAL)_charge10,residual)$(comma)$(call \
		models_of,$(SWARM_RESIDUAL)_charge02,residual),8,$(RL)/$(SWARM_RESIDUAL)_charge_dev,60)
	@# two recipes on PPO's raw advantages (sigma 0.22 and 0.05 at the start), declared with one rule
	for v in raw quiet_raw; do { $(call side_by_side,$(REBUILD) $(RL)/$(SWARM_RESIDUAL)_$${v}_seed$$s); } || exit 1; done
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call models_of,$(SWARM_RESIDUAL)_raw,residual)$(comma)$(call \
		models_of,$(SWARM_RESIDUAL)_quiet_raw,residual),8,$(RL)/$(SWARM_RESIDUAL)_raw_dev,60)
	@# ... the quiet one trained 2 M agent-steps more from its final weights
	$(call side_by_side,$(REBUILD) $(RL)/$(SWARM_RESIDUAL)_quiet_raw_more_seed$$s)
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call models_of,$(SWARM_RESIDUAL)_quiet_raw_more,residual),8,$(RL)/$(SWARM_RESIDUAL)_quiet_raw_more_dev,60)
	@# two recipes with a collision charged -2000, not -200 (sigma 0.22 and 0.05 at the start), declared with one rule
	for v in collision2000 quiet_collision2000; do { $(call side_by_side,$(REBUILD) $(RL)/$(SWARM_RESIDUAL)_$${v}_seed$$s); } \
		|| exit 1; done
	$(call swarm_dev_eval,negotiated_apf$(comma)$(call models_of,$(SWARM_RESIDUAL)_collision2000,residual)$(comma)$(call \
		models_of,$(SWARM_RESIDUAL)_quiet_collision2000,residual),8,$(RL)/$(SWARM_RESIDUAL)_collision2000_dev,60)
	@# speed-only residuals on the negotiated APF charged for their energy (sigma 0.22, sigma 0.05, gSDE), each
	@# declared with its rule, and their ablation without the charge: the first 160 development fields
	for v in energy energy_quiet energy_sde energy_uncharged; do { $(call side_by_side,$(REBUILD) \
		$(RL)/residual_mc5km_$${v}_seed$$s); } || exit 1; done
	for v in energy energy_quiet energy_sde; do $(call dev_eval,negotiated_apf$(comma)$(call \
		models_of,residual_mc5km_$${v},residual),$(RL)/residual_mc5km_$${v}_dev,160) || exit 1; done
	$(call dev_eval,$(call models_of,residual_mc5km_energy_uncharged,residual),$(RL)/residual_mc5km_energy_uncharged_dev,160)
	@# the scripted comparator: the negotiated APF with v_max at the range speed, on the same fields
	$(BIN)/apf-marl eval --controllers negotiated_apf --scenario monte_carlo_5km --episodes 160 --split development \
		--set 'uav.speed=[0,18.29]' --workers 1 --out $(RL)/residual_mc5km_energy_cap_dev --resume --no-plots
	@# the uncharged speed residual with a relative speed correction, on the same 160 development fields
	@# (and the same with its gate at [40, 120] m)
	for v in speed_relative speed_relative_gate40; do { $(call side_by_side,$(REBUILD) \
		$(RL)/residual_mc5km_$${v}_seed$$s); } || exit 1; done
	for v in speed_relative speed_relative_gate40; do $(call dev_eval,negotiated_apf$(comma)$(call \
		models_of,residual_mc5km_$${v},residual),$(RL)/residual_mc5km_$${v}_dev,160) || exit 1; done
	@# the wider-gate recipe again with training seeds 3, 4 and 5, under a rule that names energy
	$(call side_by_side,$(REBUILD) $(RL)/residual_mc5km_speed_relative_gate40_energy_seed$$s,3 4 5)
	$(call dev_eval,negotiated_apf$(comma)$(call models_of,residual_mc5km_speed_relative_gate40_energy,residual,3 4 5),$(RL)/residual_mc5km_speed_relative_gate40_energy_dev,160)
	@# the base's own sensitivity to its speed limit (2 % and 5 % either way), the first 160 development fields
	for v in 19.0 19.6 20.4 21.0; do $(BIN)/apf-marl eval --controllers negotiated_apf --scenario monte_carlo_5km \
		--episodes 160 --split development --set "uav.speed=[0,$$v]" --workers 2 \
		--out $(RL)/negotiated_apf_vmax_scan_dev/vmax$$v --resume --no-plots || exit 1; done
	@# the wider-gate recipe trained on monte_carlo_5km's own generator: development fields 0-359 (its rule reads 200-359)
	$(call side_by_side,$(REBUILD) $(RL)/residual_mc5km_speed_relative_gate40_fields5km_seed$$s)
	$(call dev_eval,negotiated_apf$(comma)$(call models_of,residual_mc5km_speed_relative_gate40_fields5km,residual),$(RL)/residual_mc5km_speed_relative_gate40_fields5km_dev,360)
	@# the wider-gate recipe as three ensembles of three seeds (0-2, 3-5, 6-8), and each seed alone,
	@# on development fields 360-519
	$(call side_by_side,$(REBUILD) $(RL)/residual_mc5km_speed_relative_gate40_ensemble_seed$$s,6 7 8)
	$(BIN)/apf-marl eval --controllers "negotiated_apf,$(ENSEMBLES),$(ENSEMBLE_SEEDS)" --scenario monte_carlo_5km \
		--split development --first-episode 360 --episodes 160 --workers 2 \
		--out $(RL)/residual_mc5km_speed_relative_gate40_ensemble_dev --resume --no-plots
	@# the rule passed: the three ensembles on the 300 test fields, and the nine seeds alone (the ablation)
	$(BIN)/apf-marl eval --controllers "negotiated_apf,$(ENSEMBLES),$(ENSEMBLE_SEEDS)" --scenario monte_carlo_5km --split test \
		--episodes 300 --workers 2 --out $(RL)/residual_mc5km_speed_relative_gate40_ensemble_test --resume --no-plots
	$(BIN)/python -m apf_marl.rl_report $(RL)

# The speed comparisons (README: "Many worlds, or one world"); VMAS comes with the bench extra.
bench: $(STAMP)
	$(BIN)/pip install --quiet -c constraints.txt -e '.[bench]'
	$(BIN)/python benchmarks/step_throughput.py
	$(BIN)/python benchmarks/vector_throughput.py
	$(BIN)/python benchmarks/swarm_scaling.py

clean:
	rm -rf $(VENV) build *.egg-info
