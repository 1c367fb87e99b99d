% The cost of the relational predicates (library(plocrl/relative_size),
% library(plocrl/adjacency)) beside the cached size bins and angle/3 they
% sit with in configuration 9: the per-call cost on cereal_box_1_1_105's
% regions (2000 rounds over its 38 regions), and the adjacency table's
% first query per frame (the frame loaded again, its contacts found) over
% every cereal_box crop and every table_1 frame. Times are CPU; the
% per-call ones minus the empty loop. Before timing, each checks its own
% answer: the crop's front face meets the table in a concave edge.
%
% Run from the checkout (release build):
%   swipl -p foreign=build/lib -p library=prolog -p library=aleph bench/bench_relational.pl
:- use_module(library(plocrl)).
:- use_module(library(plocrl/size)).
:- use_module(library(plocrl/support)).
:- use_module(library(plocrl/relative_size)).
:- use_module(library(plocrl/adjacency)).
:- use_module(library(lists)).
:- use_module(bench_support).

:- initialization(main, main).

main :-
    bench_fresh_cache(_),
    bench_scene('uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_105_depthcrop.png', [min_region_base(10)], S),
    segment(S, Rs),
    Front = r(S, 8),
    (   member(T, Rs), support(T), concave(Front, T)
    ->  true
    ;   format(user_error, "wrong answer: no concave edge between ~q and the table~n", [Front]),
        halt(1)
    ),
    forall(member(R, Rs), ( region_rel_size1_bin(R, Rs, _), region_size1_bin(R, _), angle(R, Front, _) ; true )),
    Rounds = 2000,
    length(Rs, NR),
    N is Rounds * NR,
    cpu_seconds(forall(( between(1, Rounds, _), member(R, Rs) ), true), TLoop),
    bench('region_size1_bin/2', TLoop, N,
          forall(( between(1, Rounds, _), member(R, Rs) ), region_size1_bin(R, _))),
    bench('region_rel_size1_bin/3', TLoop, N,
          forall(( between(1, Rounds, _), member(R, Rs) ), region_rel_size1_bin(R, Rs, _))),
    bench('region_rel_area_bin/3', TLoop, N,
          forall(( between(1, Rounds, _), member(R, Rs) ), region_rel_area_bin(R, Rs, _))),
    bench('angle/3 with the front face', TLoop, N,
          forall(( between(1, Rounds, _), member(R, Rs) ), ignore(angle(R, Front, _)))),
    bench('convex/2 with the front face', TLoop, N,
          forall(( between(1, Rounds, _), member(R, Rs) ), ignore(convex(R, Front)))),
    bench_data_dir(Data),
    atomic_list_concat([Data, '/uw-objects/cereal_box/*/*_depthcrop.png'], CropGlob),
    atomic_list_concat([Data, '/uw-scenes/table_1/table_1_*_depth.png'], TableGlob),
    table_cost('cereal_box crops', CropGlob, [min_region_base(10)]),
    table_cost('table_1 frames', TableGlob, [camera(kinect)]).

% The adjacency table's first query on each frame, after its segmentation.
table_cost(Label, Glob, Options) :-
    expand_file_name(Glob, Files),
    findall(T, ( member(F, Files),
                 scene_open(F, S0, Options), scene_id(S0, Id), segment(Id, _),
                 cpu_seconds(adjacent_regions(r(Id, 1), _), T) ),
            Ts),
    length(Ts, N),
    sum_list(Ts, Sum), max_list(Ts, Max),
    Mean is Sum / N * 1000, MaxMs is Max * 1000,
    format('adjacency table, ~w (~D): ~2f ms mean, ~2f ms max~n', [Label, N, Mean, MaxMs]).

bench(Name, TLoop, N, Goal) :-
    cpu_seconds(Goal, T),
    PerCall is max(0, T - TLoop) / N * 1e6,
    format('~w~t~40|~2f us per call~n', [Name, PerCall]).
