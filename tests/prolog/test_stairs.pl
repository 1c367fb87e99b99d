:- module(test_stairs, [test_stairs/0]).
:- use_module(library(plunit)).
:- use_module(library(filesex)).
:- use_module(library(process)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/experiment)).

/** <module> The stairs experiment on simulated frames (report 6 and 7.3)

A small rescue-domain set made by plocrl-simulate (SR3000, seed 1, all six
classes: 3 instance sets of 4 views each), automatic labelling, the
angle-only spec of the report's Figure 7.3 (specs/stairs_angle.b), one
trial of the folder-based split, one job (stairs against the five other
classes): the learned theory of stairs relates planes by their angles,
covers every held-out staircase view and at most 2 of the 20 held-out
views of other classes. Measured: the report's Rule 1 (three mutually
parallel planes), TP 4 of 4, FP 1 of 20; about 1.5 s of CPU.
The full experiments are in experiments/stairs.pl.
*/

test_stairs :-
    run_tests([stairs]).

% plocrl-simulate of the build whose foreign library is loaded (BUILD/lib
% -> BUILD/bin).
simulate_tool(Tool) :-
    absolute_file_name(foreign(plocrl4pl), Lib, [file_type(executable), access(read)]),
    file_directory_name(Lib, LibDir),
    file_directory_name(LibDir, Build),
    directory_file_path(Build, 'bin/plocrl-simulate', Tool),
    (   exists_file(Tool) -> true ; existence_error(file, Tool) ).

simulate(Dir, Class) :-
    simulate_tool(Tool),
    process_create(Tool, ['--class', Class, '--count', '12', '--frames-per-instance', '4',
                          '--seed', '1', '--camera', sr3000, '--out', Dir],
                   [stdout(null), process(Pid)]),
    process_wait(Pid, exit(0)).

tiny_stairs(Data, Out, experiment(stairs_tiny,
                                  [ dataset(dataset(stairs_tiny,
                                                    [ root(Data),
                                                      pattern('*_depth.png'),
                                                      camera(sr3000),
                                                      scene_options([min_region_base(175)]),
                                                      action(auto)
                                                    ])),
                                    spec(project('specs/stairs_angle.b')),
                                    split(folder),
                                    trials(1),
                                    seed(1),
                                    settings([noise=10, nodes=2000]),
                                    out(Out)
                                  ])).

fresh_dir(D) :- tmp_file(plocrl_stairs, D), make_directory(D).

:- begin_tests(stairs).

test(learned_rule_covers_held_out_stairs,
     [setup(fresh_dir(D)), cleanup(delete_directory_and_contents(D))]) :-
    directory_file_path(D, data, Data),
    directory_file_path(D, out, Out),
    forall(member(Class, [stairs, pitch_ramp, roll_ramp, box, wall, floor]),
           simulate(Data, Class)),
    tiny_stairs(Data, Out, Exp),
    experiment_prepare(Exp, [quiet(true), verbose(false), threads(2)], Prep),
    run_job(Prep, job(1, stairs), result(1, stairs, Ps)),
    memberchk(theory(Theory), Ps),
    memberchk(tp(TP), Ps), memberchk(fp(FP), Ps),
    memberchk(test_pos(NP), Ps), memberchk(test_neg(NN), Ps),
    assertion(NP =:= 4), assertion(NN =:= 20),   % one PDIS of each class held out
    assertion(Theory \== []),
    % every clause is about stairs and relates planes by their angle
    forall(member(C, Theory),
           ( assertion(C = (class(stairs, _) :- _)),
             C = (_ :- Body),
             assertion(sub_term(angle(_, _, _), Body)) )),
    assertion(TP =:= NP),                        % the held-out staircase views
    assertion(FP =< 2).                          % few views of other classes

:- end_tests(stairs).
