% The stairs experiments of the report (section 6 and 7.3) on simulated
% rescue-domain frames: stairs against pitch and roll ramps,
% boxes, walls and floors. Dataset and experiment terms for
% `./plocrl learn --experiments experiments/stairs.pl --experiment NAME`
% (read by library(plocrl/experiment), not consulted).
%
% The data is made by the simulator into the checkout's out/sim/rescue
% (ignored by git, as all of out/), never committed. From the checkout:
%
%   ./plocrl simulate --class all --count 24 --frames-per-instance 8 \
%       --seed 1 --camera sr3000 --out out/sim/rescue
%   for e in stairs_section6 stairs_angle stairs_recursive; do
%     nice -n 5 ./plocrl learn --experiments experiments/stairs.pl \
%         --experiment $e --threads 2
%   done
%
% (data elsewhere: a dataset file of your own with its root, passed with
% --datasets FILE and --dataset NAME). 6 classes x 3 instance sets (PDIS) x 8 views:
% 144 frames of the SR3000 (176x144, the report's rescue robot camera),
% objects 1-3 m away. SR3000 rather than Kinect frames: the default
% segmentation, the only one a scene option can ask for today, finds 67
% percent of the simulated SR3000 planes but 25 percent of the Kinect
% ones at 1-3 m (bench_segquality; the Kinect needs the kinect_far
% preset of cpp/core/segment_presets.hpp, which scene options cannot
% name yet). Measured on the shared 2-core machine (nice 5, disk cache
% warm after the first run): 144 frames segmented in 1-3 s; process CPU
% 12.3 s (section 6), 1.6 s (angle only), 5.5 s (recursive).
%
% Results (seed 1, 3 trials, stairs against the other five classes; test
% sets of 8 stairs and 40 other views per trial):
%   stairs_section6   accuracy 97.92 %, precision 88.89, recall 100;
%     trials 1, 2: class(stairs, A) :- member(B, A),
%         distributed_along(B, axis_X), member(C, A), dr_xy(B, C, north).
%     (trial 3: the same with dr_xz(B, C, east), and n_of_parts(A, 8))
%   stairs_angle      accuracy 97.22 %, precision 85.93, recall 100;
%     every trial: the report's Figure 7.3 Rule 1, three mutually
%     parallel planes: class(stairs, A) :- member(B, A), member(C, A),
%         angle(B, C, '0 ± 15'), member(D, A), angle(B, D, '0 ± 15'),
%         angle(C, D, '0 ± 15').
%   stairs_recursive  accuracy 87.50 %, precision 68.66, recall 66.67;
%     class(stairs, A) :- A = [B|C], member(D, C), angle(B, D, '90 ± 15'),
%         member(E, C), angle(D, E, '0 ± 15').
%     and in trial 1 the recursive clause (training cover 16 of 16, 0
%     negatives): class(stairs, A) :- A = [_|B], B = [_|C], class(stairs, C).

% The simulated frames in the real data's layout: root/<class>/<class>_<k>/
% <class>_<k>_1_<frame>_depth.png, full camera frames (no crop, no
% companions: the _labels.png ground truth is not a mask), made by the
% simulate command above into the checkout's out/sim/rescue. Automatic
% labelling: all regions of a frame form one example of its class, the
% floor's included (as a robot sees it; the report labelled its stairs
% region sets by hand). min_region_base 175: the report's planar value.
dataset(sim_rescue,
        [ root(project('out/sim/rescue')),
          classes(all),
          pattern('*_depth.png'),
          file_step(1),
          camera(sr3000),
          scene_options([min_region_base(175)]),
          action(auto)
        ]).

% Report section 6: the stairs specification (every feature of Figure
% 6.1, class(Class, RegionSet) examples). The folder-based split, 3 trials
% (each tests one of the 3 PDIS of every class), noise 10 as in 7.1,
% nodes 2000 (the report's 10000 cut to fit a few minutes on 2 cores).
experiment(stairs_section6,
           [ dataset(sim_rescue),
             datasets(project('experiments/stairs.pl')),
             spec(stairs),
             split(folder),
             trials(3),
             seed(1),
             settings([noise=10, nodes=2000]),
             out('out/stairs_section6')
           ]).

% Report Figure 7.3: the same examples and only angle/3, member/2 and
% n_of_parts/2 (specs/stairs_angle.b).
experiment(stairs_angle,
           [ dataset(sim_rescue),
             datasets(project('experiments/stairs.pl')),
             spec(project('specs/stairs_angle.b')),
             split(folder),
             trials(3),
             seed(1),
             settings([noise=10, nodes=2000]),
             out('out/stairs_angle')
           ]).

% Report section 7.3: the recursive description. The report's modes and
% determinations (specs/stairs_recursive.b) in the class(Class, Set) form
% the runner writes (specs/stairs_recursive_class.b: the recursive
% literal is class(stairs, Tail)).
experiment(stairs_recursive,
           [ dataset(sim_rescue),
             datasets(project('experiments/stairs.pl')),
             spec(project('specs/stairs_recursive_class.b')),
             split(folder),
             trials(3),
             seed(1),
             settings([noise=10, nodes=2000]),
             out('out/stairs_recursive')
           ]).
