% The cost of library(plocrl)'s lazy features as Prolog sees them: loading
% a scene (segmenting it, or reading the disk cache), the first query of a
% feature (computed) against later ones (cached), and the per-call cost of
% the Prolog layer over the foreign call. Every figure is checked: the
% cached answers must equal the first ones, or the bench stops.
%
% The last part is one learning run of the ILP engine (balls against cereal
% boxes, specs/config1.b), the features computed lazily as the search asks,
% against computing every feature of every region, pair and example set up
% front (export_features/3 to a file), from the same warm disk cache.
%
% Run from the checkout (release build):
%   swipl -p foreign=build/lib -p library=prolog -p library=aleph bench/bench_features.pl
% Prints a table; it never passes or fails on time.
:- use_module(library(plocrl)).
:- use_module(library(plocrl/features_native), [region_feature_bin_native/3]).   % timed apart
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(bench_support).
:- use_module(library(filesex), [delete_directory_and_contents/1, copy_file/2,
                                 directory_file_path/3]).
:- use_module(library(aleph), [read_all/1, aleph_induce/2]).

:- initialization(main, main).

% The frames: a full Kinect frame and three uw-objects crops.
frame(table_1_60, 'uw-scenes/table_1/table_1_60_depth.png', [camera(kinect)]).
frame(coffee_mug_1_1_10, 'uw-objects/coffee_mug/coffee_mug_1/coffee_mug_1_1_10_depthcrop.png',
      [min_region_base(10)]).
frame(ball_1_1_10, 'uw-objects/ball/ball_1/ball_1_1_10_depthcrop.png', [min_region_base(10)]).
frame(cereal_box_1_1_101, 'uw-objects/cereal_box/cereal_box_1/cereal_box_1_1_101_depthcrop.png',
      [min_region_base(10)]).

main :-
    bench_fresh_cache(Cache),
    bench_data_dir(Data),
    forall(frame(Id, Rel, Options),
           ( atomic_list_concat([Data, /, Rel], File),
             scene_register(Id, File, Options) )),
    format('~w~t~28|~w~t~20+~w~t~14+~w~n', [figure, scene, time, per]),
    forall(frame(Id, _, _), bench_scene(Id)),
    bench_overhead(table_1_60),
    bench_learning_run,
    delete_directory_and_contents(Cache).

row(What, Id, Seconds, Count, Unit) :-
    (   Unit == ms
    ->  Per is Seconds * 1000 / Count
    ;   Per is Seconds * 1.0e6 / Count
    ),
    format('~w~t~28|~w~t~20+~2f ~w~t~14+~w~n', [What, Id, Per, Unit, Count]).

wall(Goal, Seconds) :-
    get_time(T0),
    call(Goal),
    get_time(T1),
    Seconds is T1 - T0.

check(Name, A, B) :-
    (   A == B -> true ; format(user_error, 'bench ~w: answers differ~n', [Name]), halt(1) ).

region_answers(Rs, As) :-
    findall(R-[A,B,C,D,E,F,G,H,I,J],
            ( member(R, Rs),
              normal_spherical_theta(R, A), normal_spherical_phi(R, B),
              ch_ratio(R, C), ratio_xy(R, D), ratio_yz(R, E), ratio_xz(R, F),
              distributed_along(R, G), obb_ratio12(R, H), obb_ratio13(R, I),
              obb_ratio23(R, J) ),
            As).

pair_answers(Rs, As) :-
    findall(P-Q-[A,B,C,D],
            ( member(P, Rs), member(Q, Rs), P \== Q,
              angle(P, Q, A), rel_dif_nv_alpha(P, Q, B),
              rel_dif_nv_phi(P, Q, C), rel_dif_nv_theta(P, Q, D) ),
            As).

dr_answers(Rs, As) :-
    findall(P-Q-D-E,
            ( member(P, Rs), member(Q, Rs), P \== Q,
              ( dr_xy(P, Q, D) -> true ; D = none ),
              ( dr_xz(P, Q, E) -> true ; E = none ) ),
            As).

bench_scene(Id) :-
    % segmentation, then the same scene from the disk cache
    plocrl_clear_disk_cache,
    plocrl_flush_cache,
    wall(segment(Id, Rs), TSeg),
    length(Rs, N),
    row('load: segment', Id, TSeg, 1, ms),
    plocrl_flush_cache,
    wall(segment(Id, Rs1), TDisk),
    check(disk, Rs, Rs1),
    row('load: disk cache', Id, TDisk, 1, ms),
    wall(segment(Id, _), TMem),
    row('load: memory', Id, TMem, 1, ms),
    % the ten single-region features of every region: first, then cached
    first_then_cached(region, '10 region features', Id, N, region_answers(Rs)),
    % four pair features of every ordered pair
    NP is N * (N - 1),
    first_then_cached(pair, '4 pair features', Id, NP, pair_answers(Rs)),
    % directional relations: the first query builds the scene's tables
    first_then_cached(dr, 'dr_xy+dr_xz', Id, NP, dr_answers(Rs)),
    % the region set of the whole scene
    first_then_cached(set, '3 set features', Id, 1, set_answers(Rs)).

%   Answers(A) twice, the first time computed and the second from the
%   cache: the answers must be equal, and each time is a row What, first
%   and What, cached (Count calls).
first_then_cached(Name, What, Id, Count, Answers) :-
    wall(call(Answers, A1), T1),
    wall(call(Answers, A2), T2),
    check(Name, A1, A2),
    format(atom(First), '~w, first', [What]),
    format(atom(Cached), '~w, cached', [What]),
    row(First, Id, T1, Count, us),
    row(Cached, Id, T2, Count, us).

set_answers(Rs, S) :-
    rs_obb_ratio12(Rs, S), rs_obb_ratio13(Rs, _), rs_obb_ratio23(Rs, _).

% The Prolog layer's share of a cached call: obb_ratio12/2 against the
% foreign predicate it calls, 100000 calls each, minus the loop itself.
bench_overhead(Id) :-
    segment(Id, [R|_]),
    obb_ratio12(R, Bin),
    Count = 100000,
    wall(forall(between(1, Count, _), true), TLoop),
    wall(forall(between(1, Count, _), obb_ratio12(R, Bin)), TPl),
    wall(forall(between(1, Count, _), region_feature_bin_native(obb_ratio12, R, Bin)), TNat),
    TP is max(0, TPl - TLoop),
    TN is max(0, TNat - TLoop),
    row('obb_ratio12/2 cached call', Id, TP, Count, us),
    row('  of which foreign call', Id, TN, Count, us),
    wall(forall(between(1, Count, _), angle(r(Id, 1), r(Id, 2), _)), TA),
    TA1 is max(0, TA - TLoop),
    row('angle/3 cached call', Id, TA1, Count, us).

% One learning run: lazy (the engine's queries) against eager (everything).
learn_frame(ball, 'ball/ball_1/ball_1_1_', [10, 20, 30, 40]).
learn_frame(ball, 'ball/ball_2/ball_2_1_', [10, 20, 30, 40]).
learn_frame(cereal_box, 'cereal_box/cereal_box_1/cereal_box_1_1_', [101, 103, 105, 107]).
learn_frame(cereal_box, 'cereal_box/cereal_box_2/cereal_box_2_1_', [101, 103, 105, 107]).

bench_learning_run :-
    bench_data_dir(Data),
    findall(C-Rs,
            ( learn_frame(C, Prefix, Ns), member(N, Ns),
              format(atom(File), '~w/uw-objects/~w~w_depthcrop.png', [Data, Prefix, N]),
              exists_file(File),
              scene_open(File, S, [min_region_base(10)]),
              segment(S, Rs) ),
            Examples),
    length(Examples, NE),
    tmp_file(bench_learn, Dir),
    make_directory(Dir),
    directory_file_path(Dir, ball, Stem),
    file_name_extension(Stem, b, B), copy_file('specs/config1.b', B),
    file_name_extension(Stem, f, F), file_name_extension(Stem, n, Nf),
    setup_call_cleanup(( open(F, write, P), open(Nf, write, Q) ),
                       forall(member(C-Rs, Examples),
                              ( C == ball -> format(P, '~q.~n', [class(ball, Rs)])
                              ; format(Q, '~q.~n', [class(ball, Rs)]) )),
                       ( close(P), close(Q) )),
    % lazy: features computed while the engine searches
    plocrl_flush_cache,
    plocrl_reset_cache_statistics,
    wall(( read_all(Stem), aleph_induce([verbose=0], Theory) ), TLazy),
    length(Theory, NC),
    plocrl_cache_statistic(hits, Calls),
    plocrl_cache_statistic(regions_computed, LR),
    plocrl_cache_statistic(pairs_computed, LP),
    % eager: every feature of the same scenes and example sets, up front
    findall(Rs, member(_-Rs, Examples), Sets),
    findall(Id, ( member(_-[r(Id, _)|_], Examples) ), Ids),
    plocrl_flush_cache,
    plocrl_reset_cache_statistics,
    directory_file_path(Dir, 'features.b', Out),
    wall(export_features(Ids, Out, [sets(Sets)]), TEager),
    plocrl_cache_statistic(regions_computed, ER),
    plocrl_cache_statistic(pairs_computed, EP),
    delete_directory_and_contents(Dir),
    (   NC > 0 -> true ; format(user_error, 'bench learning run: no theory~n', []), halt(1) ),
    format('~nlearning run: ~D examples, ~D clauses learned, ~D feature queries~n', [NE, NC, Calls]),
    format('  lazy (during the search): ~D of ~D regions, ~D of ~D pairs computed; run ~2f s~n',
           [LR, ER, LP, EP, TLazy]),
    format('  eager (every feature first): ~2f s before learning could start~n', [TEager]),
    Ratio is TEager / TLazy,
    format('  eager feature time / lazy learning run = ~3f~n', [Ratio]).
