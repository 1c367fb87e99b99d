% Tests of library(plocrl) on a real frame: the README's interactive
% session, the desk and the wall, every predicate for every region.
:- use_module(library(plunit)).
:- use_module(library(plocrl)).
:- use_module(plocrl/support).

test_plocrl :-
    run_tests([plocrl_session, plocrl_table]).

:- initialization(use_temp_cache(_)).

% The desk top: the largest region whose normal points up (-y in the
% camera frame, within 45 degrees).
desk_top(Rs, Desk) :-
    largest_(Rs, [R]>>( region_feature(R, normal_y, Y), Y < -0.7071 ), Desk).

% The wall: in table_1_60.png (the colour frame) the wall shows between the
% window sill and the back of the desk, image rows 130 to 180 (the window's
% blinds above it are slanted slats, not a wall). It is the largest region
% facing the camera (normal within about 37 degrees of -z) whose mass
% projects into that band (Kinect model: f = 570.3, cy = 240).
wall_band(table_1_60, 130, 180).

wall(Id, Rs, Wall) :-
    wall_band(Id, Top, Bottom),
    largest_(Rs, [R]>>( region_feature(R, normal_z, Z), Z < -0.8,
                        region_feature(R, mass_y, Y), region_feature(R, mass_z, D),
                        Row is 570.3 * Y / D + 240,
                        Row >= Top, Row =< Bottom ),
             Wall).

largest_(Rs, Cond, Best) :-
    findall(C-R, ( member(R, Rs), call(Cond, R), region_feature(R, point_count, C) ), CRs),
    max_member(_-Best, CRs).

:- begin_tests(plocrl_session).

% ?- scene_open('../shared/data/uw-scenes/table_1/table_1_60_depth.png', S,
%               [camera(kinect)]), segment(S, Rs), member(R, Rs), obb_ratio12(R, B).
test(interactive_query, [true(Bins == Expected)]) :-
    table_frame(60, File),
    findall(R-B,
            ( scene_open(File, S, [camera(kinect)]),
              segment(S, Rs),
              member(R, Rs),
              obb_ratio12(R, B)
            ),
            Pairs),
    pairs_values(Pairs, Bins),
    segment(table_1_60, Rs1),
    length(Rs1, N),
    length(Pairs, N),
    findall(B, ( member(R, Rs1), obb_ratio12(R, B) ), Expected),
    forall(member(B, Bins), ratiobin(B)).

test(handle_prints_its_id, [true(Text == '<plocrl_scene>(table_1_60)')]) :-
    table_frame(60, File),
    scene_open(File, S, [camera(kinect)]),
    format(atom(Text), '~q', [S]).

test(handle_and_id_are_one_scene, [true(Rs1 == Rs2)]) :-
    table_frame(60, File),
    scene_open(File, S, [camera(kinect)]),
    segment(S, Rs1),
    segment(table_1_60, Rs2).

test(region_terms, [true(Rs = [r(table_1_60, 1)|_])]) :-
    open_table(60, Id),
    segment(Id, Rs),
    forall(nth1(I, Rs, R), R == r(table_1_60, I)).

:- end_tests(plocrl_session).

:- begin_tests(plocrl_table).

test(regions_found, [true(N >= 10)]) :-
    open_table(60, Id),
    scene_region_count(Id, N).

test(desk_and_wall_at_right_angles, [true(Bin == '90 ± 15')]) :-
    open_table(60, Id),
    segment(Id, Rs),
    desk_top(Rs, Desk),
    wall(Id, Rs, Wall),
    Desk \== Wall,
    angle(Desk, Wall, Bin),
    angle(Wall, Desk, Bin),
    angle(Desk, Wall, '90 ± 15').

test(desk_top_is_the_largest_region_and_horizontal) :-
    open_table(60, Id),
    segment(Id, Rs),
    desk_top(Rs, Desk),
    findall(C-R, ( member(R, Rs), region_feature(R, point_count, C) ), CRs),
    max_member(_-Desk, CRs),
    region_feature(Desk, normal_spherical_theta, Theta),
    assertion(abs(Theta - -90) < 15),
    normal_spherical_theta(Desk, '-90 ± 15').

test(every_region_answers_every_predicate) :-
    open_table(60, Id),
    segment(Id, Rs),
    forall(member(R, Rs),
           ( normal_spherical_theta(R, A1), anglebin(A1),
             normal_spherical_phi(R, A2), anglebin(A2),
             ch_ratio(R, B1), ratiobin(B1),
             ratio_xy(R, B2), ratiobin(B2),
             ratio_yz(R, B3), ratiobin(B3),
             ratio_xz(R, B4), ratiobin(B4),
             distributed_along(R, X), axis(X),
             obb_ratio12(R, B5), ratiobin(B5),
             obb_ratio13(R, B6), ratiobin(B6),
             obb_ratio23(R, B7), ratiobin(B7),
             region(R)
           )).

test(every_pair_answers_the_pair_predicates) :-
    open_table(60, Id),
    segment(Id, Rs),
    forall(( member(R1, Rs), member(R2, Rs), R1 \== R2 ),
           ( angle(R1, R2, A), anglebin(A),
             angle(R2, R1, A),
             rel_dif_nv_alpha(R1, R2, Al), anglebin(Al),
             rel_dif_nv_alpha(R2, R1, Al),
             rel_dif_nv_phi(R1, R2, P), anglebin(P),
             rel_dif_nv_theta(R1, R2, T), anglebin(T)
           )).

% dr pairs: a relation or none (dropped by the redundancy elimination),
% dropped both ways; converse relations where kept.
test(directional_relations_are_converse_or_dropped) :-
    open_table(60, Id),
    segment(Id, Rs),
    forall(( member(R1, Rs), member(R2, Rs), R1 \== R2,
             member(P, [dr_xy, dr_xz]) ),
           ( G12 =.. [P, R1, R2, D12],
             G21 =.. [P, R2, R1, D21],
             (   call(G12)
             ->  direction(D12),
                 call(G21),
                 converse_(D12, D21)
             ;   \+ call(G21)
             )
           )).

% Some relations are kept, and the front view of a desk scene has objects
% north of (above) the desk's front region.
test(directional_relations_exist, [true(N > 0)]) :-
    open_table(60, Id),
    segment(Id, Rs),
    aggregate_all(count, ( member(A, Rs), member(B, Rs), dr_xy(A, B, _) ), N).

test(region_set_features) :-
    open_table(60, Id),
    segment(Id, Rs),
    length(Rs, N),
    n_of_parts(Rs, N),
    rs_obb_ratio12(Rs, B12), ratiobin(B12),
    rs_obb_ratio13(Rs, B13), ratiobin(B13),
    rs_obb_ratio23(Rs, B23), ratiobin(B23),
    Rs = [_, _, _|_],
    Rs = [A, B|_],
    n_of_parts([A, B], 2),
    rs_obb_ratio12([A, B], _).

% The bins agree with the raw values they come from.
test(bins_match_raw_values) :-
    open_table(60, Id),
    segment(Id, Rs),
    forall(member(R, Rs),
           ( region_feature(R, normal_spherical_phi, Phi),
             normal_spherical_phi(R, Bin),
             angle_centre_(Bin, C),
             % the label's half-width, whichever rule binning.hpp uses
             assertion(abs(Phi - C) =< 15 + 1.0e-9),
             region_feature(R, obb_d1, D1),
             region_feature(R, obb_d2, D2),
             assertion(D1 >= D2),
             region_feature(R, obb_ratio12, Ratio),
             assertion(abs(Ratio - D1/D2) < 1.0e-6 * Ratio)
           )).

:- end_tests(plocrl_table).

converse_(north, south).
converse_(south, north).
converse_(east, west).
converse_(west, east).
converse_(covers, is_covered).
converse_(is_covered, covers).
converse_(covers, covers).             % equal rectangles (directional.hpp)
converse_(connected, connected).

angle_centre_(Bin, C) :-
    sub_atom(Bin, B, _, _, ' ± '),
    sub_atom(Bin, 0, B, _, Num),
    atom_number(Num, C0),
    (   sub_atom(Bin, 0, _, _, '-') -> C is -abs(C0) ; C = C0 ).
