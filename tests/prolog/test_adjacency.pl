% Tests of library(plocrl/adjacency) on real frames whose truth is plain
% from their colour pictures and annotations: a cereal box crop seen from
% a corner, the desk of uw-scenes table_1, the osd boxes on their table;
% symmetry, laziness and the error contract.
:- use_module(library(plunit)).
:- use_module(library(csv)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/adjacency)).
:- use_module(library(plocrl/support)).
:- use_module(library(plocrl/size)).
:- use_module(library(plocrl/scene_labels)).
:- use_module(plocrl/support).

test_adjacency :-
    run_tests([plocrl_adjacency, plocrl_adjacency_errors]).

:- initialization(use_temp_cache(_)).

fresh :-
    plocrl_flush_cache,
    adjacency_flush.

user:term_expansion((test(Name) :- Body), (test(Name, [setup(fresh)]) :- Body)).
user:term_expansion((test(Name, Opts0) :- Body), (test(Name, [setup(fresh)|Opts0]) :- Body)) :-
    is_list(Opts0),
    \+ memberchk(setup(_), Opts0).

% cereal_box_1_1_105: its colour crop (cereal_box_1_1_105_crop.png) shows
% the box from a corner, its front and its right side face, standing on
% the table. Segmentation leaves narrow strips along the vertical edge
% between the two faces (the normals blur across it).
cereal(Id) :- open_object('cereal_box/cereal_box_1/cereal_box_1_1_105', Id).

% The largest region by hull area, and the largest whose normal is at
% least 60 degrees from it: the two faces.
box_faces(Id, Front, Side) :-
    segment(Id, Rs),
    largest(Rs, Front),
    include([R]>>( R \== Front, pair_feature(Front, R, angle, A), A >= 60 ), Rs, Others),
    largest(Others, Side).

largest(Rs, R) :-
    findall(A-R0, ( member(R0, Rs), region_area(R0, A) ), Ps),
    max_member(_-R, Ps).

% The pixel (1-based column, row) of a region's mass in the full 640x480
% Kinect frame (the UW camera model of ../shared/data/README.md).
mass_pixel(R, U, V) :-
    region_feature(R, mass_x, X), region_feature(R, mass_y, Y), region_feature(R, mass_z, Z),
    U is X * 570.3 / Z + 320,
    V is Y * 570.3 / Z + 240.

% The annotated boxes of a table_1 frame: box(Category, Top, Bottom, Left, Right).
frame_boxes(N, Boxes) :-
    shared_file('data/uw-scenes/table_1/bboxes.csv', File),
    csv_read_file(File, Rows, [skip_header('#'), convert(true)]),
    findall(box(C, T, B, L, R), member(row(N, C, _, T, B, L, R), Rows), Boxes).

in_box(R, box(_, T, B, L, Ri)) :-
    mass_pixel(R, U, V),
    U >= L, U =< Ri, V >= T, V =< B.

desk(Id, Desk) :-
    segment(Id, Rs),
    member(Desk, Rs), support(Desk), !.

upright(R) :-
    angle_to_support(R, '90 ± 15').

:- begin_tests(plocrl_adjacency).

test(cereal_box_faces_meet_convexly) :-
    cereal(Id),
    box_faces(Id, Front, Side),
    pair_feature(Front, Side, angle, A),
    assertion(A > 80),
    % the crease strip: convex with both faces, and so is the edge
    segment(Id, Rs),
    findall(M, ( member(M, Rs), convex(Front, M), convex(M, Side) ), Strips),
    assertion(Strips \== []),
    Strips = [M|_],
    edge_elevation(Front, M, E1), edge_elevation(M, Front, E2),
    assertion(E1 + E2 < -6).

test(cereal_box_stands_on_the_table) :-
    cereal(Id),
    box_faces(Id, Front, Side),
    segment(Id, Rs),
    include(support, Rs, Table),
    assertion(Table \== []),
    assertion(( member(T, Table), concave(Front, T) )),
    assertion(( member(T2, Table), concave(Side, T2) )),
    assertion(\+ ( member(T3, Table), ( convex(Front, T3) ; convex(Side, T3) ) )).

% The room seen behind the turntable lies across a depth jump from the
% box: next to it in the image, never adjacent.
test(cereal_box_background_not_adjacent) :-
    cereal(Id),
    segment(Id, Rs),
    include(background, Rs, Background),
    assertion(Background \== []),
    forall(( member(B, Background), member(O, Rs), object_region(O) ),
           assertion(\+ adjacent(B, O))).

% table_1_60 (colour frame table_1_60.png): the Raisin Bran box stands
% upright on the desk, its box in bboxes.csv (cereal_box 4: rows 53-209,
% columns 397-520); the wall under the window meets the desk at its back;
% the desk's front edge is in view at the bottom.
test(table_desk_and_cereal_box_concave) :-
    open_table(60, Id),
    desk(Id, Desk),
    frame_boxes(60, Boxes),
    memberchk(box(cereal_box, T, B, L, R), Boxes),
    segment(Id, Rs),
    include([X]>>in_box(X, box(cereal_box, T, B, L, R)), Rs, InBox),
    largest(InBox, Face),
    assertion(upright(Face)),
    assertion(concave(Desk, Face)),
    assertion(concave(Face, Desk)).

test(table_desk_and_wall_concave) :-
    open_table(60, Id),
    desk(Id, Desk),
    frame_boxes(60, Boxes),
    adjacent_regions(Desk, Ns),
    % upright, above the desk, and in no object's box: the wall
    include([W]>>( upright(W), support_height(W, H), H > 0,
                   \+ ( member(Bx, Boxes), in_box(W, Bx) ) ), Ns, Walls),
    assertion(Walls \== []),
    forall(member(W, Walls), assertion(concave(Desk, W))).

% Nothing stands under the desk's top near it: what touches it from below
% its plane is its front edge (3 strips here, 73-78 degrees from up).
test(table_desk_front_edge_convex) :-
    open_table(60, Id),
    desk(Id, Desk),
    adjacent_regions(Desk, Ns),
    include([E]>>( support_height(E, H), H < 0 ), Ns, Edges),
    assertion(Edges \== []),
    forall(member(E, Edges), assertion(convex(Desk, E))).

% osd learn0: two boxes on a table, every point labelled with its object
% (0 the table). Wherever a box touches the table the corner is concave.
test(osd_boxes_on_the_table_concave) :-
    shared_file('data/osd/learn/learn0.pcd', File),
    scene_register(learn0, File, []),
    region_objects(learn0, Ps),
    findall(T-B, ( member(T-0, Ps), member(B-O, Ps), integer(O), O >= 2, adjacent(T, B) ), Pairs),
    length(Pairs, N),
    assertion(N >= 2),
    forall(member(T-B, Pairs), assertion(concave(T, B))).

test(symmetric_and_never_reflexive) :-
    cereal(Id),
    segment(Id, Rs),
    forall(( member(A, Rs), adjacent_regions(A, Ns), member(B, Ns) ),
           ( assertion(adjacent(B, A)),
             edge_kind(A, B, K), assertion(edge_kind(B, A, K)),
             adjacency_contacts(A, B, C), assertion(adjacency_contacts(B, A, C)),
             assertion(C >= 5) )),
    forall(member(A, Rs), assertion(\+ adjacent(A, A))),
    assertion(\+ adjacency_contacts(r(Id, 1), r(Id, 1), _)).

test(contacts_of_far_regions_zero) :-
    cereal(Id),
    box_faces(Id, Front, _),
    segment(Id, Rs),
    once(( member(R, Rs), R \== Front, \+ adjacent(Front, R),
           adjacency_contacts(Front, R, 0) )),
    assertion(\+ edge_elevation(Front, R, _)).

test(edge_kind_checks_a_bound_kind) :-
    cereal(Id),
    box_faces(Id, Front, _),
    adjacent_regions(Front, [N|_]),
    edge_kind(Front, N, K),
    assertion(memberchk(K, [convex, concave, neither])),
    once(( member(Other, [convex, concave, neither]), Other \== K )),
    assertion(\+ edge_kind(Front, N, Other)).

test(computed_once_per_scene) :-
    cereal(Id),
    adjacency_statistics(C0, _),
    segment(Id, Rs),
    forall(( member(A, Rs), member(B, Rs) ), ignore(adjacent(A, B))),
    adjacency_statistics(C1, H1),
    assertion(C1 - C0 =:= 1), assertion(H1 >= 1),
    % a flush of the scene cache drops the table with the scene
    plocrl_flush_cache,
    adjacent_regions(r(Id, 1), _),
    adjacency_statistics(C2, _),
    assertion(C2 - C1 =:= 1),
    adjacency_flush,
    adjacency_statistics(_, H3),
    assertion(H3 =:= 0).

:- end_tests(plocrl_adjacency).

:- begin_tests(plocrl_adjacency_errors).

test(unbound_region, [error(instantiation_error)]) :-
    adjacent(_, r(x, 1)).
test(unbound_second, [error(instantiation_error)]) :-
    cereal(Id), adjacent(r(Id, 1), _).
test(not_a_region, [error(type_error(region, foo))]) :-
    convex(foo, r(x, 1)).
test(unknown_scene, [error(existence_error(scene, no_such_scene_xyz))]) :-
    concave(r(no_such_scene_xyz, 1), r(no_such_scene_xyz, 2)).
test(unknown_region, [error(existence_error(region, r(Id, 999)))]) :-
    cereal(Id), adjacent(r(Id, 1), r(Id, 999)).
test(unknown_region_list, [error(existence_error(region, r(Id, 0)))]) :-
    cereal(Id), adjacent_regions(r(Id, 0), _).
test(two_scenes_fail, [fail]) :-
    cereal(Id), open_object('coffee_mug/coffee_mug_1/coffee_mug_1_1_15', Mug),
    adjacent(r(Id, 1), r(Mug, 1)).
test(bad_kind, [error(domain_error(edge_kind, round))]) :-
    cereal(Id), edge_kind(r(Id, 1), r(Id, 2), round).
test(kind_not_an_atom, [error(type_error(edge_kind, 3))]) :-
    cereal(Id), edge_kind(r(Id, 1), r(Id, 2), 3).

:- end_tests(plocrl_adjacency_errors).
