% Small real experiments for tests/prolog/test_experiment_tree.pl and
% tests/prolog/test_protocol.pl: four classes of the embedded uw-objects
% frames (3 PDIS each, every 3rd file), the multi-class tree with
% configuration 5's tests or with sizes and counts by thresholds, 2
% trials of the folder split. out(...) is set by the tests.
experiment(tree5,
           [ dataset(uw_objects_embedded),
             dataset_options([classes([ball, cereal_box, spray, water_bottle]), file_step(3)]),
             scene_options([min_region_base(10)]),
             spec(tree5), split(folder), trials(2), seed(1), learner(tree),
             settings([minpos=2, prune_tree=true]) ]).
experiment(tree6,
           [ dataset(uw_objects_embedded),
             dataset_options([classes([ball, cereal_box, spray, water_bottle]), file_step(3)]),
             scene_options([min_region_base(10)]),
             spec(tree6), split(folder), trials(2), seed(1), learner(tree),
             settings([minpos=2, prune_tree=true]) ]).
experiment(tree6_all,
           [ dataset(uw_objects_embedded),
             dataset_options([file_step(3)]),
             scene_options([min_region_base(10)]),
             spec(tree6), split(folder), trials(1), seed(1), learner(tree),
             settings([minpos=2, prune_tree=true]) ]).
experiment(tree9,
           [ dataset(uw_objects_embedded),
             dataset_options([classes([ball, cereal_box, spray, water_bottle]), file_step(3)]),
             scene_options([min_region_base(10)]),
             spec(tree9), split(folder), trials(1), seed(1), learner(tree),
             settings([minpos=2, prune_tree=true]) ]).
