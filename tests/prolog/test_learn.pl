:- module(test_learn, [test_learn/0]).
:- use_module(library(plunit)).
:- use_module(front_end, [script_run/6]).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil), [read_file_to_terms/3, read_file_to_string/3]).
:- use_module(library(filesex), [directory_file_path/3, delete_directory_and_contents/1]).
:- use_module(library(plocrl)).

/** <module> End-to-end tests of `./plocrl learn` (experiments/learn.pl): scene options

A dataset's own scene options hold under `learn --dataset`, and only a
flag (--camera, --min-region-base, --preset, --step, --normal-radius)
replaces them; a one-class run is an error that says why, and a theory
of ground facts only makes the run fail unless allowed. The dataset is
fixtures_learn/datasets.pl (17 real crops). `--max-jobs 0
--precompute=false` prepares the run (frames listed, registered and
segmented, the manifest written) and learns nothing, so each test takes
a second; the manifest, OUT/scenes.pl, holds the options every scene was
segmented under.
*/

test_learn :-
    run_tests([plocrl_learn]).

here_dir(Dir) :-
    module_property(test_learn, file(Here)),
    file_directory_name(Here, Dir).

datasets_file(F) :-
    here_dir(Dir),
    directory_file_path(Dir, 'fixtures_learn/datasets.pl', F).

%   learn(+Args, -Status, -Output, -Errors): experiments/learn.pl in a
%   fresh swipl, as the front end runs it.
learn(Args, Status, Output, Errors) :-
    script_run('.', 'experiments/learn.pl', Args, Status, Output, Errors).

prepare(Out, Flags, Status, Errors) :-
    datasets_file(DF),
    append(['--datasets', DF, '--dataset', own_options, '--out', Out,
            '--trials', '1', '--max-jobs', '0', '--precompute=false'], Flags, Args),
    learn(Args, Status, _, Errors).

fresh_dir(D) :- tmp_file(plocrl_learn, D).
remove_dir(D) :- catch(delete_directory_and_contents(D), _, true).

manifest(Out, Scenes) :-
    directory_file_path(Out, 'scenes.pl', F),
    read_file_to_terms(F, Scenes, []).

% Every scene's options, without its loc (which differs per frame).
scene_options_of(Scenes, Options) :-
    findall(Os, ( member(scene(_, _, Os0), Scenes),
                  exclude([O]>>( O = loc(_) ), Os0, Os) ),
            All),
    sort(All, Options).

:- begin_tests(plocrl_learn).

% learn --dataset keeps the dataset's own min_region_base(40) and
% normal_radius(4) (no base 10 forced over them): the 17 frames are
% segmented under them, and a crop has the regions scene_open/3 gives it
% under the same options.
test(dataset_options_hold, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    prepare(Out, [], Status, Errors),
    assertion(Status == 0),
    manifest(Out, Scenes),
    length(Scenes, NS),
    assertion(NS == 17),
    scene_options_of(Scenes, Options),
    assertion(Options == [[camera(kinect), min_region_base(40), normal_radius(4)]]),
    assertion(\+ sub_string(Errors, _, _, _, "ERROR")),
    assertion(\+ sub_string(Errors, _, _, _, "(object default)")),   % the dataset chose
    Scenes = [scene(Id, File, Os)|_],
    load_scene_manifest_copy(Out),
    scene_input_default(Id, crop, Base),
    assertion(Base == 40.0),
    scene_region_count(Id, N),
    scene_open(File, S2, [id(learn_check)|Os]),
    scene_region_count(S2, N2),
    assertion(N == N2).

% Each flag replaces the dataset's option of the same name; the others
% hold.
test(flags_replace_dataset_options, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    prepare(Out, ['--min-region-base', '20', '--preset', kinect_far, '--step', '2',
                  '--camera', xtion], Status, _),
    assertion(Status == 0),
    manifest(Out, Scenes),
    scene_options_of(Scenes, Options),
    assertion(Options == [[camera(xtion), normal_radius(4), min_region_base(20),
                           preset(kinect_far), step(2)]]).

test(normal_radius_flag, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    prepare(Out, ['--normal-radius', '6'], Status, _),
    assertion(Status == 0),
    manifest(Out, Scenes),
    scene_options_of(Scenes, Options),
    assertion(Options == [[camera(kinect), min_region_base(40), normal_radius(6)]]).

test(step_flag_wins_over_cloud_step, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    prepare(Out, ['--step', '3'], Status, _),
    assertion(Status == 0),
    manifest(Out, [scene(Id, _, Os)|_]),
    assertion(last(Os, step(3))),
    load_scene_manifest_copy(Out),
    scene_registered(Id, _, Registered),
    assertion(subtract([xstep(3), ystep(3)], Registered, [])).

% A bad flag value is an error naming it, and the run does not start.
test(bad_flag_value, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    prepare(Out, ['--normal-radius', '40'], Status, Errors),
    assertion(Status \== 0),
    assertion(sub_string(Errors, _, _, _, "normal_radius")),
    directory_file_path(Out, 'scenes.pl', M),
    assertion(\+ exists_file(M)).

% One class has no negatives (they are the other classes' examples), and
% its theory would cover everything: an error naming the reason, no
% result written.
test(one_class_is_an_error, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    datasets_file(DF),
    learn(['--datasets', DF, '--dataset', own_options, '--out', Out, '--trials', '1',
           '--classes', ball], Status, Output, Errors),
    assertion(Status \== 0),
    assertion(sub_string(Errors, _, _, _,
                         "one class (ball): its negatives would be the other classes' examples, and there are none")),
    assertion(\+ sub_string(Output, _, _, _, "100")),
    directory_file_path(Out, 'trial_1', Trial),
    assertion(\+ exists_directory(Trial)).

% With one node and clauses of one literal the engine finds no rule and
% keeps each training positive as a ground fact: learn names each such
% theory and exits 1; --allow-degenerate accepts them (the resumed run
% reads the same results).
test(ground_facts_only_theory_fails, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    datasets_file(DF),
    Args = ['--datasets', DF, '--dataset', own_options, '--out', Out, '--trials', '1',
            '--nodes', '1', '--clauselength', '1', '--quiet=true'],
    learn(Args, Status, _, Errors),
    assertion(Status == 1),
    assertion(sub_string(Errors, _, _, _,
                         "trial 1, class ball: the theory is 6 ground facts only (memorised training examples, no rule)")),
    assertion(sub_string(Errors, _, _, _, "2 theories learned no rule (--allow-degenerate accepts them)")),
    append(Args, ['--allow-degenerate=true'], Args2),
    learn(Args2, Status2, _, Errors2),
    assertion(Status2 == 0),
    assertion(sub_string(Errors2, _, _, _, "class coffee_mug: the theory is 5 ground facts only")).

% A frame that keeps no region (a base of 2000 leaves the fixture's crops none)
% would give an example with an empty region set: learn names the frames
% and stops before any job unless --allow-empty.
test(empty_region_set_stops_the_run, [setup(fresh_dir(Out)), cleanup(remove_dir(Out))]) :-
    prepare(Out, ['--min-region-base', '2000'], Status, Errors),
    assertion(Status \== 0),
    assertion(sub_string(Errors, _, _, _, "found `[ball_1_1_40,ball_1_2_20,")),
    assertion(sub_string(Errors, _, _, _, "17 examples have an empty region set: these frames kept no region")),
    fresh_dir(Out2),
    prepare(Out2, ['--min-region-base', '2000', '--allow-empty'], Status2, Errors2),
    remove_dir(Out2),
    assertion(Status2 == 0),
    assertion(sub_string(Errors2, _, _, _, "examples have an empty region set")).

:- end_tests(plocrl_learn).

% The manifest registers the scenes in this process too.
load_scene_manifest_copy(Out) :-
    directory_file_path(Out, 'scenes.pl', F),
    load_scene_manifest(F).
