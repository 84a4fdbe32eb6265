# Scene sets of the benchmark workflow (bench/Snakefile, scripts/bench).
# A scene id names how scene-gen makes it:
#   <preset>-<seed>     scene-gen --preset <preset> --seed <seed>
#   houseexpo-<name>    scene-gen --house-expo tests/data/real/house_expo/<name>.json
#   map-<name>          scene-gen --floor-map of the repository's map <name>
#                       (bench/Snakefile MAPS: willow = tests/data/real/willow)
# `presets` expands to <preset>-<seed> for every listed preset and seed.
# conformity: the completeness levels of the Fig. 13 sweep (fractions of
# a tensor run's final strict coverage, bench/conformity.sh); the set's
# tensor runs then log their steps.
# Variants: every planner (explore --planner) and, for the tensor planner,
# every ablation (explore's switch of that name; interp-linear is
# --interp linear). Seeds are explore's depth-noise seeds.

quick:
  # 2 small scenes x every planner, one seed: the workflow's own tests
  # (tests/workflow); 10 runs, about 6 min with -j2 on this 2-core machine
  # when it is quiet (30 min under a load of 12).
  scenes: [small-1, small-2]
  planners: [tensor, frontier, harmonic, potential, nbv]
  ablations: []
  seeds: [0]

fig13:
  # The Fig. 13 conformity sweep alone (bench/conformity.sh): tensor runs
  # with step logs on 3 small and 1 medium scene, one seed; TF, PF and GF
  # of the same partial maps at 30, 60 and 100 % of each run's final
  # coverage. About 25 CPU-minutes here.
  scenes: [small-1, small-2, small-3, medium-7]
  planners: [tensor]
  ablations: []
  seeds: [0]
  conformity: [0.3, 0.6, 1.0]

standard:
  # What fits in about an hour with -j2 here while the machine is shared
  # with other builds (load 12-16 on 2 cores: a small-scene run took 5-7
  # min instead of 1-2): two small test scenes, tensor, frontier and every
  # tensor ablation, one noise seed: 14 runs. The CIs are over 2 scenes,
  # so they are wide; the set is meant to grow (seeds: [0, 1, 2], more
  # scenes) on a quiet machine.
  scenes: [small-1, small-2]
  planners: [tensor, frontier]
  ablations: [no-global-routing, no-topo-control, interp-linear, fixed-camera,
              no-smoothing]
  seeds: [0]
  conformity: [0.3, 0.6, 1.0]

full:
  # For a cluster (scripts/bench full --slurm): >= 100 scenes, procedural
  # presets x seeds plus the repository's HouseExpo plan and map_server
  # map extruded into scenes, every planner and ablation, three seeds.
  presets:
    small: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18,
            19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34,
            35]
    medium: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18,
             19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32, 33, 34]
    large: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18,
            19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30]
  # (the map_server test maps are too small for the robot: not used)
  scenes: [houseexpo-0004d52d, map-willow]
  planners: [tensor, frontier, harmonic, potential, nbv]
  ablations: [no-global-routing, no-topo-control, interp-linear, fixed-camera,
              no-smoothing]
  seeds: [0, 1, 2]
  conformity: [0.3, 0.6, 1.0]
