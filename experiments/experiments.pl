% Named experiments for `./plocrl learn --experiment NAME`
% (library(plocrl/experiment), read by experiment_definition/3): a dataset
% of experiments/datasets.pl, a spec of specs/, the split and the engine
% settings. Command-line options override any of these.

% The demo (`./plocrl demo`): the embedded uw-objects subset (data/, 208
% frames, 6 classes x 3 PDIS) with the recommended configuration (below:
% the multi-class tree of specs/tree7.b, C4.5's settings), 10 trials of
% the folder-based split.
experiment(demo,
           [ dataset(uw_objects_embedded),
             scene_options([min_region_base(10)]),
             spec(tree7),
             learner(tree),
             split(folder),
             trials(10),
             seed(1),
             settings([minpos=2, prune_tree=true, confidence=0.25, mingain=0.05, tree_depth=6]),
             out('out/demo/learn')
           ]).

% Report 7.1/7.2 on the full uw-objects data (every 5th frame), the
% basic and the extended PLOCRL (Figure 7.1 configurations 1 and 5),
% 10 trials of the folder-based split, the report's settings.
experiment(uw_config1,
           [ dataset(uw_objects),
             scene_options([min_region_base(10)]),
             spec(config1),
             split(folder),
             trials(10),
             seed(1),
             settings([noise=10]),
             out('out/uw_config1')
           ]).

experiment(uw_config5,
           [ dataset(uw_objects),
             scene_options([min_region_base(10)]),
             spec(config5),
             split(folder),
             trials(10),
             seed(1),
             settings([noise=10]),
             out('out/uw_config5')
           ]).

% Plain k-fold on the embedded frames, ignoring their PDIS folders.
experiment(embedded_kfold,
           [ dataset(uw_objects_embedded),
             scene_options([min_region_base(10)]),
             spec(config5),
             split(kfold(3)),
             seed(1),
             settings([noise=10, nodes=1000]),
             out('out/embedded_kfold')
           ]).

% Box against cylinder objects of the labelled OSD scenes
% (learn0..16 boxes, learn33..44 cylinders), one example per object (its
% regions by majority point label), plain k-fold over scenes so a scene's
% objects never sit in both training and test. Settings fixed in advance:
% k = 5 (12 cylinder scenes: 2-3 per fold), the report's noise 10, nodes
% 1000 as in the demo. min_region_base(20), fixed in advance: the planar
% default 175 is for walls and table tops; the objects here cover a few
% thousand points of the 640x480 frame, so 10 (the uw-objects crops' value)
% to 50 keeps their faces as regions; 20 is the middle, chosen before any
% result was seen.
experiment(osd_kfold,
           [ dataset(osd),
             scene_options([min_region_base(20)]),
             spec(config5),
             split(kfold(5)),
             seed(1),
             settings([noise=10, nodes=1000]),
             out('out/osd_kfold')
           ]).

% The recommended configuration: what `./plocrl learn --data DIR` runs on
% any folder in the UW layout (DIR replaces this dataset's root; its
% camera, crop, companions and scene options stay). Change the product's
% configuration here and nowhere else. It is the choice of the
% leave-classes-out protocol (experiments/PROTOCOL.md, ./plocrl protocol):
% the multi-class tree on configuration 5's tests with sizes and counts
% compared by thresholds and the curved primitives (specs/tree7.b), C4.5's
% settings (a branch keeps 2 examples, pessimistic pruning at confidence
% 0.25, mingain 0.05 bits, depth at most 6), every frame of each instance
% set, the folder split, 10 trials, seed 1.
experiment(recommended,
           [ dataset(uw_objects),
             dataset_options([file_step(1)]),
             scene_options([min_region_base(10)]),
             spec(tree7),
             learner(tree),
             split(folder),
             trials(10),
             seed(1),
             settings([minpos=2, prune_tree=true, confidence=0.25, mingain=0.05, tree_depth=6]),
             out('out/recommended')
           ]).

