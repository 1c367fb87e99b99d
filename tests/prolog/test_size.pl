/*  Tests of library(plocrl/size) on real uw-objects crops: values against
    the paper's raw features, bins, the error contract, laziness, and
    lteq/gteq in a tiny induce that learns a size threshold.

    swipl -p library=prolog -p library=aleph -p foreign=BUILD/lib \
          -g "load_test_files([])" -g run_tests -t halt tests/prolog/test_size.pl
*/
:- module(test_size, [test_size/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/size)).
:- use_module(library(aleph)).
:- use_module(plocrl/support).
:- use_module(library(filesex), [directory_file_path/3, delete_directory_and_contents/1]).

test_size :- run_tests([plocrl_size, plocrl_size_errors, plocrl_size_learn]).

:- initialization(use_temp_cache(_)).

cereal(Id) :- open_object('cereal_box/cereal_box_1/cereal_box_1_1_105', Id).
mug(Id)    :- open_object('coffee_mug/coffee_mug_1/coffee_mug_1_1_15', Id).

regions(Id, Rs) :- segment(Id, Rs).

close_to(X, Y, Tol) :- abs(X - Y) =< Tol.

% The length bin edges in metres, as documented (1, 2, 4, ... 64 cm).
edges([0.01, 0.02, 0.04, 0.06, 0.08, 0.12, 0.16, 0.24, 0.32, 0.48, 0.64]).

% The expected bin of a length: the number of edges at or below it.
expected_bin(V, Bin) :-
    edges(Es),
    include([E]>>(V >= E), Es, Below),
    length(Below, K),
    findall(B, size_bin(B), Bins),
    nth0(K, Bins, Bin).

:- begin_tests(plocrl_size).

test(cereal_box_larger_than_mug) :-
    cereal(C), mug(M),
    regions(C, CRs), regions(M, MRs),
    rs_size1(CRs, C1), rs_size1(MRs, M1),
    rs_size2(CRs, C2), rs_size2(MRs, M2),
    rs_area(CRs, CA), rs_area(MRs, MA),
    assertion(C1 > M1), assertion(C2 > M2), assertion(CA > MA),
    % a tabletop crop seen from about a metre: tens of centimetres
    assertion(between_(0.15, 1.0, C1)),
    assertion(between_(0.05, 0.4, M1)).

test(extents_sorted_and_match_obb_features,
     [forall(( (cereal(Id) ; mug(Id)), regions(Id, Rs), member(R, Rs) ))]) :-
    region_size1(R, D1), region_size2(R, D2), region_size3(R, D3),
    assertion(D1 >= D2), assertion(D2 >= D3), assertion(D3 >= 0),
    region_feature(R, obb_d1, O1), region_feature(R, obb_d2, O2), region_feature(R, obb_d3, O3),
    % rounded to the millimetre
    assertion(close_to(D1, O1, 0.0005001)),
    assertion(close_to(D2, O2, 0.0005001)),
    assertion(close_to(D3, O3, 0.0005001)),
    region_extent(R, d1, E1), assertion(E1 == D1),
    region_extent(R, area, A), region_area(R, A1), assertion(A == A1).

% The hull of a region's points in its plane lies inside its OBB's two
% largest sides and contains a triangle of its hull diameter and width.
test(area_between_hull_bounds, [forall(( cereal(Id), regions(Id, Rs), member(R, Rs) ))]) :-
    region_area(R, A),
    region_size1(R, D1), region_size2(R, D2),
    region_feature(R, hull_diameter, Di), region_feature(R, hull_width, W),
    assertion(A =< D1 * D2 + 0.00002),
    assertion(A >= Di * W / 2 - 0.00002).

test(set_values) :-
    cereal(Id), regions(Id, Rs),
    rs_size1(Rs, S1), set_feature(Rs, rs_obb_d1, O1),
    assertion(close_to(S1, O1, 0.0005001)),
    rs_size3(Rs, S3), set_feature(Rs, rs_obb_d3, O3),
    assertion(close_to(S3, O3, 0.0005001)),
    rs_area(Rs, A),
    foldl([R, A0, A1]>>(region_area(R, X), A1 is A0 + X), Rs, 0, Sum),
    length(Rs, N),
    assertion(close_to(A, Sum, N * 0.00001)),
    rs_regions(Rs, Count), assertion(Count == N),
    rs_extent(Rs, count, Count2), assertion(Count2 == N),
    % a subset is a set of its own, with a smaller total area
    Rs = [R1, R2|_],
    rs_area([R1, R2], A12), assertion(A12 < A),
    region_area(R1, X1), region_area(R2, X2),
    assertion(close_to(A12, X1 + X2, 0.00002)).

test(bins_follow_the_values, [forall(( (cereal(Id) ; mug(Id)), regions(Id, Rs), member(R, Rs) ))]) :-
    region_size1(R, D1), region_size1_bin(R, B1),
    % the bin is taken from the unrounded value: compare away from edges
    (   edges(Es), member(E, Es), abs(D1 - E) < 0.0006
    ->  true
    ;   expected_bin(D1, B1x), assertion(B1 == B1x)
    ),
    region_size1_bin(R, B1),                    % bound: checked
    once(( size_bin(Other), Other \== B1 )),
    assertion(\+ region_size1_bin(R, Other)),
    region_area_bin(R, AB), assertion(area_bin(AB)).

test(set_bins) :-
    cereal(Id), regions(Id, Rs),
    rs_size1(Rs, V), rs_size1_bin(Rs, B),
    expected_bin(V, B),
    rs_area_bin(Rs, AB), area_bin(AB),
    rs_size2_bin(Rs, B2), rs_size3_bin(Rs, B3),
    findall(X, size_bin(X), Bins),
    once(nth0(I1, Bins, B)), once(nth0(I2, Bins, B2)), once(nth0(I3, Bins, B3)),
    assertion(I1 >= I2), assertion(I2 >= I3).

test(bin_names) :-
    findall(B, size_bin(B), Ls),
    findall(B, area_bin(B), As),
    assertion(Ls = ['0-1cm', '1-2cm', '2-4cm'|_]),
    assertion(last(Ls, '64cm+')),
    assertion(last(As, '4096cm2+')),
    length(Ls, 12), length(As, 12).

test(lazy_and_dropped_with_the_scene) :-
    plocrl_flush_cache,
    cereal(Id),
    size_statistics(R0, S0),
    region_size1(r(Id, 1), _),
    region_area(r(Id, 1), _),
    region_size3_bin(r(Id, 1), _),
    size_statistics(R1, S1),
    assertion(R1 - R0 =:= 1), assertion(S1 =:= S0),
    regions(Id, Rs),
    rs_size1(Rs, _), rs_area(Rs, _), rs_size2_bin(Rs, _),
    size_statistics(R2, S2),
    length(Rs, N),
    assertion(R2 - R1 =:= N - 1), assertion(S2 - S1 =:= 1),
    % a flush drops the scene, and its sizes with it
    plocrl_flush_cache,
    region_size1(r(Id, 1), _),
    size_statistics(R3, _),
    assertion(R3 - R2 =:= 1).

test(lteq_gteq) :-
    assertion(lteq(1, 2)), assertion(lteq(0.5, 0.5)), assertion(\+ lteq(3, 2.5)),
    assertion(gteq(2, 1)), assertion(gteq(0.5, 0.5)), assertion(\+ gteq(2.5, 3)).

:- end_tests(plocrl_size).

between_(Lo, Hi, X) :- X >= Lo, X =< Hi.

:- begin_tests(plocrl_size_errors).

test(unbound_region, [error(instantiation_error)]) :-
    region_size1(_, _).
test(unbound_number, [error(instantiation_error)]) :-
    region_size1(r(_, 1), _).
test(not_a_region, [error(type_error(region, foo))]) :-
    region_area(foo, _).
test(float_number, [error(type_error(region, r(x, 1.0)))]) :-
    region_area(r(x, 1.0), _).
test(unknown_scene, [error(existence_error(scene, no_such_scene_xyz))]) :-
    region_size1(r(no_such_scene_xyz, 1), _).
test(unknown_region, [error(existence_error(region, r(Id, 999)))]) :-
    mug(Id),
    region_size1(r(Id, 999), _).
test(region_zero, [error(existence_error(region, r(Id, 0)))]) :-
    mug(Id),
    region_size1_bin(r(Id, 0), _).
test(bad_which, [error(domain_error(region_size, d4))]) :-
    mug(Id), region_extent(r(Id, 1), d4, _).
test(count_is_for_sets, [error(domain_error(region_size, count))]) :-
    mug(Id), region_extent(r(Id, 1), count, _).
test(bad_set_which, [error(domain_error(set_size, volume))]) :-
    mug(Id), rs_extent([r(Id, 1)], volume, _).
test(empty_set, [error(domain_error(non_empty_list, []))]) :-
    rs_size1([], _).
test(not_a_list, [error(type_error(list, foo))]) :-
    rs_area(foo, _).
test(partial_list, [error(instantiation_error)]) :-
    mug(Id), rs_size1([r(Id, 1)|_], _).
test(bad_element, [error(type_error(region, bar))]) :-
    mug(Id), rs_size2([r(Id, 1), bar], _).
test(mixed_scenes, [fail]) :-
    mug(M), cereal(C),
    rs_size1([r(M, 1), r(C, 1)], _).
test(bin_not_a_bin, [error(domain_error(size_bin, big))]) :-
    mug(Id), region_size1_bin(r(Id, 1), big).
test(bin_not_an_atom, [error(type_error(size_bin, 3))]) :-
    mug(Id), region_size1_bin(r(Id, 1), 3).
test(area_bin_checked_as_area, [error(domain_error(area_bin, '8-12cm'))]) :-
    mug(Id), region_area_bin(r(Id, 1), '8-12cm').
test(set_bin_wrong_bin_fails) :-
    mug(Id), regions(Id, Rs),
    rs_size1_bin(Rs, B),
    once(( size_bin(O), O \== B )),
    \+ rs_size1_bin(Rs, O).
test(lteq_unbound, [error(instantiation_error)]) :-
    lteq(1, _).
test(gteq_not_a_number, [error(type_error(number, a))]) :-
    gteq(a, 1).

:- end_tests(plocrl_size_errors).

		 /*******************************
		 *        A TINY INDUCE         *
		 *******************************/

% Every 20th cereal box and coffee mug crop of the first PDIS of each.
frames_(Pdis, Files) :-
    format(atom(Rel), 'data/uw-objects/~w', [Pdis]),
    shared_file(Rel, Dir),
    directory_file_path(Dir, '*_depthcrop.png', Pat),
    expand_file_name(Pat, All0), sort(All0, All),
    findall(F, ( nth0(I, All, F), I mod 20 =:= 0 ), Files).

region_sets(Pdis, Sets) :-
    frames_(Pdis, Fs),
    findall(Rs, ( member(F, Fs), scene_open(F, S, [min_region_base(10)]),
                  segment(S, Rs), Rs \== [] ), Sets).

spec('% cereal boxes against coffee mugs by the size of the whole region set
:- use_module(library(plocrl/size)).
:- set(clauselength, 3).
:- set(minpos, 2).
:- set(noise, 0).
:- lazy_evaluate(gteq/2).
:- lazy_evaluate(lteq/2).
:- modeh(1, class(#class_name, +region_set)).
:- modeb(1, rs_size1(+region_set, -size)).
:- modeb(1, gteq(+size, #size)).
:- modeb(1, lteq(+size, #size)).
:- determination(class/2, rs_size1/2).
:- determination(class/2, gteq/2).
:- determination(class/2, lteq/2).
class_name(C) :- atom(C).
').

write_problem(Dir, Pos, Neg, Stem) :-
    directory_file_path(Dir, cereal_box, Stem),
    spec(Spec),
    file_name_extension(Stem, b, B), file_name_extension(Stem, f, F), file_name_extension(Stem, n, N),
    setup_call_cleanup(open(B, write, SB), write(SB, Spec), close(SB)),
    setup_call_cleanup(open(F, write, SF),
                       forall(member(Rs, Pos), format(SF, '~q.~n', [class(cereal_box, Rs)])),
                       close(SF)),
    setup_call_cleanup(open(N, write, SN),
                       forall(member(Rs, Neg), format(SN, '~q.~n', [class(cereal_box, Rs)])),
                       close(SN)).

:- begin_tests(plocrl_size_learn, [setup(( tmp_file(size_learn, D), make_directory(D), nb_setval(size_dir, D) )),
                                   cleanup(( nb_getval(size_dir, D), delete_directory_and_contents(D) ))]).

% Every cereal box crop is wider than every mug crop: one clause with a
% lower bound, which lazy evaluation puts at the margin: the midpoint
% between the smallest cereal box and the widest mug.
test(learns_a_size_threshold) :-
    region_sets('cereal_box/cereal_box_1', Pos),
    region_sets('coffee_mug/coffee_mug_1', Neg),
    length(Pos, NP), assertion(NP >= 3),
    length(Neg, NN), assertion(NN >= 3),
    maplist(rs_size1, Pos, PV), maplist(rs_size1, Neg, NV),
    min_list(PV, MinPos), max_list(NV, MaxNeg),
    assertion(MinPos > MaxNeg),
    nb_getval(size_dir, D),
    write_problem(D, Pos, Neg, Stem),
    with_output_to(string(_), ( read_all(Stem), aleph_induce([verbose=0], Theory) )),
    assertion(Theory = [(class(cereal_box, A) :- rs_size1(A, B), gteq(B, _))]),
    Theory = [(_ :- _, gteq(_, T))],
    assertion(abs(T - (MinPos + MaxNeg) / 2) < 0.001),
    % the rule covers every positive and no negative
    forall(member(V, PV), assertion(V >= T)),
    forall(member(V, NV), assertion(V < T)).

:- end_tests(plocrl_size_learn).
