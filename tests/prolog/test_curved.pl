% Tests of library(plocrl/curved) on real uw-objects crops: a ball's
% regions lie on a sphere, a bottle's on a cylinder standing on the table,
% a cereal box has neither; bins, raw values, the error contract, the
% per-scene cache.
:- use_module(library(plunit)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/curved)).
:- use_module(plocrl/support).
:- use_module(library(plocrl/scene_labels), [region_objects/3]).

test_curved :-
    run_tests([plocrl_curved]).

:- initialization(use_temp_cache(_)).

% The regions of object Obj of an OSD scene, as the osd experiments make
% the example (min_region_base(20); a region belongs to the object holding
% most of its points).
osd_object(Scene, Class, Obj, Rs) :-
    format(atom(Rel), 'data/osd/learn/~w.pcd', [Scene]),
    shared_file(Rel, Path),
    atom_concat(test_curved_, Scene, Id),
    scene_register(Id, Path, [min_region_base(20)]),
    region_objects(Id, [class(Class)], Pairs),
    findall(R, member(R-object(Class, Obj), Pairs), Rs),
    assertion(Rs \== []).

% A crop under the household-object segmentation (report 7.1).
crop(Name, Id) :-
    object_frame(Name, Path),
    atomic_list_concat(Parts, /, Name),
    last(Parts, Id),
    scene_register(Id, Path, [camera(kinect), min_region_base(10)]).

regions(Id, Rs) :-
    scene_region_count(Id, N),
    findall(r(Id, I), between(1, N, I), Rs).

kinds(Id, Kinds) :-
    regions(Id, Rs),
    findall(K, ( member(R, Rs), curved_kind(R, K) ), Ks),
    msort(Ks, Kinds).

:- begin_tests(plocrl_curved).

test(ball_is_a_sphere) :-
    crop('ball/ball_1/ball_1_1_15', Id),
    regions(Id, Rs),
    include([R]>>sphere(R), Rs, Spheres),
    length(Spheres, NS),
    assertion(NS >= 10),                 % 13 of its 18 regions
    assertion(\+ ( member(R, Rs), cylinder(R) )),
    Spheres = [S|_],
    radius(S, Bin),
    assertion(Bin == '3-4 cm'),
    curved_value(S, radius, Radius),
    assertion(between_(0.03, 0.04, Radius)),
    curved_value(S, coverage, Coverage),
    assertion(Coverage > 90),
    assertion(rs_has_sphere(Rs)),
    assertion(\+ rs_has_cylinder(Rs)).

test(bottle_is_a_standing_cylinder) :-
    crop('water_bottle/water_bottle_2/water_bottle_2_1_105', Id),
    regions(Id, Rs),
    include([R]>>cylinder(R), Rs, Cylinders),
    length(Cylinders, NC),
    assertion(NC >= 8),                  % 12 of its 25 regions
    Cylinders = [C|_],
    radius(C, Bin),
    assertion(Bin == '3-4 cm'),
    curved_value(C, axis_y, AxisY),
    assertion(AxisY < -0.5),             % up in the camera frame
    % The table under it: some region at 0 ± 15 from the axis.
    assertion(( member(P, Rs), axis_angle(C, P, '0 ± 15') )),
    % A bound bin checks it.
    once(( member(P2, Rs), axis_angle(C, P2, A2) )),
    assertion(axis_angle(C, P2, A2)),
    axis_angle_value(C, P2, Degrees),
    assertion(between_(0, 90, Degrees)),
    % Never with itself, nor with another region of the same cylinder.
    assertion(\+ axis_angle(C, C, _)),
    Cylinders = [_, C2|_],
    assertion(\+ axis_angle(C, C2, _)),
    assertion(rs_has_cylinder(Rs)).

test(cereal_box_is_neither) :-
    crop('cereal_box/cereal_box_1/cereal_box_1_1_105', Id),
    kinds(Id, Kinds),
    assertion(\+ memberchk(cylinder, Kinds)),
    assertion(\+ memberchk(sphere, Kinds)),
    regions(Id, Rs),
    assertion(\+ rs_has_cylinder(Rs)),
    assertion(\+ rs_has_sphere(Rs)),
    Rs = [R|_],
    assertion(\+ radius(R, _)).

% OSD: a cylinder 20 cm across whose lid and side are one smooth
% component, which is one with the table under it (the sensor blurs the
% contact); split at the table's plane and the lid's, its side is a
% cylinder.
test(osd_cylinder_standing_on_the_table) :-
    osd_object(learn33, cylinder, 2, Rs),
    assertion(rs_has_cylinder(Rs)),
    include([R]>>cylinder(R), Rs, Cylinders),
    Cylinders = [C|_],
    radius(C, Bin),
    assertion(Bin == '7-10 cm'),        % 9.8 cm
    curved_value(C, axis_y, AxisY),
    assertion(AxisY < -0.5),            % standing: up in the camera frame
    curved_value(C, normal_deviation, Deviation),
    assertion(Deviation < 15).

% OSD: a box seen on two faces; a circle through them fits within the
% noise bound (RMS 4.2 mm), but the faces' normals turn by 90 degrees
% where an arc's would turn smoothly.
test(osd_box_corner_is_no_cylinder) :-
    osd_object(learn8, box, 3, Rs),
    assertion(\+ rs_has_cylinder(Rs)),
    assertion(\+ rs_has_sphere(Rs)).

test(radius_bins) :-
    findall(B, radius_bin(B), Bins),
    assertion(Bins == ['1-2 cm', '2-3 cm', '3-4 cm', '4-5 cm', '5-7 cm', '7-10 cm', '10-25 cm']).

test(computed_once_per_scene) :-
    crop('coffee_mug/coffee_mug_1/coffee_mug_1_1_15', Id),
    curved_statistics(C0, _),
    regions(Id, Rs),
    forall(member(R, Rs), ignore(cylinder(R))),
    forall(member(R, Rs), ignore(radius(R, _))),
    curved_statistics(C1, _),
    assertion(C1 =:= C0 + 1),
    curved_flush,
    curved_statistics(_, Cached),
    assertion(Cached =:= 0),
    plocrl_flush_cache,          % read again from disk, with its summary
    forall(member(R, Rs), ignore(cylinder(R))),
    curved_statistics(C2, _),
    assertion(C2 =:= C1),
    plocrl_disable_disk_cache,   % a new segmentation in memory: fitted again
    call_cleanup(( plocrl_flush_cache,
                   forall(member(R, Rs), ignore(cylinder(R))) ),
                 use_temp_cache(_)),
    curved_statistics(C3, _),
    assertion(C3 =:= C1 + 1).

% Everything the predicates give of each region and pair of a scene.
answers(Id, Answers) :-
    regions(Id, Rs),
    findall(R-K-Vs, ( member(R, Rs), curved_kind(R, K),
                      findall(N=V, ( member(N, [plane_rms, radius, rms, coverage, length,
                                                axis_x, axis_y, axis_z]),
                                     curved_value(R, N, V) ), Vs) ), Regions),
    findall(C-P-D, ( member(C, Rs), member(P, Rs), axis_angle_value(C, P, D) ), Angles),
    Answers = Regions-Angles.

cache_stat(Name, Value) :-
    plocrl_cache_statistics(Stats),
    Stat =.. [Name, Value],
    memberchk(Stat, Stats).

% The scene's summary fitted afresh, with nothing of it on disk.
fresh_answers(Id, Answers) :-
    plocrl_clear_disk_cache,
    plocrl_flush_cache,
    curved_flush,
    curved_statistics(C0, _),
    answers(Id, Answers),
    curved_statistics(C1, _),
    assertion(C1 =:= C0 + 1).

test(summary_read_back_from_disk) :-
    crop('water_bottle/water_bottle_2/water_bottle_2_1_105', Id),
    cache_stat(curved_writes, W0),
    fresh_answers(Id, Fresh),
    cache_stat(curved_writes, W1),
    assertion(W1 =:= W0 + 1),
    Fresh = Regions-Angles,
    assertion(memberchk(_-cylinder-_, Regions)),
    assertion(Angles \== []),
    plocrl_flush_cache,
    curved_flush,
    curved_statistics(C0, _),
    cache_stat(curved_disk_hits, H0),
    answers(Id, Read),
    curved_statistics(C1, _),
    cache_stat(curved_disk_hits, H1),
    assertion(C1 =:= C0),          % not fitted again
    assertion(H1 =:= H0 + 1),
    assertion(Read == Fresh).      % floats bit for bit

test(truncated_cache_file_is_recomputed) :-
    crop('ball/ball_1/ball_1_1_15', Id),
    fresh_answers(Id, Fresh),
    use_temp_cache(Dir),
    directory_files(Dir, Names),
    include([N]>>file_name_extension(_, plseg, N), Names, [File]),
    directory_file_path(Dir, File, Path),
    read_file_to_codes(Path, Codes, [type(binary)]),
    length(Codes, Size),
    Half is Size // 2,
    length(Prefix, Half),
    append(Prefix, _, Codes),
    setup_call_cleanup(open(Path, write, Out, [type(binary)]),
                       format(Out, '~s', [Prefix]),
                       close(Out)),
    plocrl_flush_cache,
    curved_flush,
    cache_stat(disk_corrupt, K0),
    curved_statistics(C0, _),
    answers(Id, Again),
    cache_stat(disk_corrupt, K1),
    curved_statistics(C1, _),
    assertion(K1 =:= K0 + 1),
    assertion(C1 =:= C0 + 1),      % fitted again
    assertion(Again == Fresh).

% With the disk cache off (a classifier's frames), the summary is made
% lazily: its components are fitted as queries reach them. Every answer is
% the one of the whole summary, on a crop and on a full desk frame.
lazy_answers(Path, Answers) :-
    plocrl_disable_disk_cache,
    call_cleanup(( plocrl_flush_cache, curved_flush,
                   scene_register(lazy_scene, Path, [camera(kinect), min_region_base(10)]),
                   answers(lazy_scene, Answers) ),
                 ( scene_unregister(lazy_scene), use_temp_cache(_) )).

whole_answers(Path, Answers) :-
    plocrl_clear_disk_cache, plocrl_flush_cache, curved_flush,
    scene_register(whole_scene, Path, [camera(kinect), min_region_base(10)]),
    call_cleanup(answers(whole_scene, Answers), scene_unregister(whole_scene)).

renamed(From-To, R0-K-Vs, R-K-Vs) :- rename_region(From-To, R0, R).
renamed_angle(From-To, C0-P0-D, C-P-D) :-
    rename_region(From-To, C0, C), rename_region(From-To, P0, P).
rename_region(From-To, r(From, N), r(To, N)).

test(lazy_summary_answers_as_the_whole_one) :-
    object_frame('coffee_mug/coffee_mug_1/coffee_mug_1_1_15', Crop),
    table_frame(60, Desk),
    forall(member(Path, [Crop, Desk]),
           ( lazy_answers(Path, LR-LA),
             whole_answers(Path, WR0-WA0),
             maplist(renamed(whole_scene-lazy_scene), WR0, WR),
             maplist(renamed_angle(whole_scene-lazy_scene), WA0, WA),
             assertion(LR == WR),
             assertion(LA == WA) )),
    assertion(memberchk(_-cylinder-_, LR)).

% A classifier's frames come and go: the summary of a scene unregistered
% (a lazy one keeps its frame) is dropped when the next is kept.
test(summaries_of_scenes_gone_are_dropped) :-
    object_frame('coffee_mug/coffee_mug_1/coffee_mug_1_1_15', Mug),
    object_frame('ball/ball_1/ball_1_1_15', Ball),
    plocrl_disable_disk_cache,
    call_cleanup(( plocrl_flush_cache, curved_flush,
                   gone_scene(gone_a, Mug),
                   curved_statistics(_, Cached1),
                   scene_unregister(gone_a),
                   gone_scene(gone_b, Ball),
                   curved_statistics(_, Cached2),
                   scene_unregister(gone_b) ),
                 use_temp_cache(_)),
    assertion(Cached1 =:= 1),
    assertion(Cached2 =:= 1).

gone_scene(Id, Path) :-
    scene_register(Id, Path, [camera(kinect), min_region_base(10)]),
    regions(Id, Rs),
    forall(member(R, Rs), ignore(cylinder(R))).

test(unbound_region, [error(instantiation_error)]) :-
    cylinder(_).

test(not_a_region, [error(type_error(region, foo))]) :-
    sphere(foo).

test(no_such_region, [error(existence_error(region, r(ball_1_1_15, 999)))]) :-
    crop('ball/ball_1/ball_1_1_15', _),
    cylinder(r(ball_1_1_15, 999)).

test(no_such_scene, [error(existence_error(scene, no_scene_here))]) :-
    sphere(r(no_scene_here, 1)).

test(bad_radius_bin, [error(domain_error(radius_bin, '3 cm'))]) :-
    crop('ball/ball_1/ball_1_1_15', Id),
    regions(Id, Rs),
    once(( member(S, Rs), sphere(S) )),
    radius(S, '3 cm').

test(bad_angle_bin, [error(domain_error(anglebin, right))]) :-
    crop('water_bottle/water_bottle_2/water_bottle_2_1_105', Id),
    regions(Id, Rs),
    once(( member(C, Rs), cylinder(C) )),
    once(( member(P, Rs), \+ cylinder(P) )),
    axis_angle(C, P, right).

test(unknown_value, [error(domain_error(curved_value, colour))]) :-
    crop('ball/ball_1/ball_1_1_15', Id),
    regions(Id, Rs),
    once(( member(S, Rs), sphere(S) )),
    curved_value(S, colour, _).

:- end_tests(plocrl_curved).

between_(Lo, Hi, X) :- X >= Lo, X =< Hi.
