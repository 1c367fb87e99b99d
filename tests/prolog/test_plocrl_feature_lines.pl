% Tests of library(plocrl/feature_lines): a line (one foreign call over a
% whole list) gives the bits and the errors of the single feature calls
% in turn, on real frames; the element join's hook offers lines only for
% the tests they are exact for.
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(plocrl)).
:- use_module(library(aleph)).
:- use_module(plocrl/support).

test_plocrl_feature_lines :-
    run_tests([feature_lines]).

:- initialization(use_temp_cache(_)).

% The line the single calls give: bit I set when Goal holds with V on the
% I-th element (the element join's line_bits/4, written out).
calls_line(L, V, Goal, Bits) :-
    calls_line(L, 0, V, Goal, 0, Bits).

calls_line([], _, _, _, B, B).
calls_line([E|Es], I, V, Goal, B0, B) :-
    (   \+ \+ ( V = E, call(Goal) ) -> B1 is B0 \/ (1 << I) ; B1 = B0 ),
    I1 is I + 1,
    calls_line(Es, I1, V, Goal, B1, B).

% What a goal does: its bits, or the formal term of its error.
outcome(G, Out) :-
    catch(( call(G) -> Out = true ; Out = false ), error(F, _), Out = error(F)).

region_features([normal_spherical_theta, normal_spherical_phi, ch_ratio, ratio_xy, ratio_yz,
                 ratio_xz, distributed_along, obb_ratio12, obb_ratio13, obb_ratio23]).
pair_features([angle, dr_xy, dr_xz, rel_dif_nv_alpha, rel_dif_nv_phi, rel_dif_nv_theta]).

bins_of(distributed_along, Bs) :- !, findall(B, axis(B), Bs).
bins_of(F, Bs) :- memberchk(F, [dr_xy, dr_xz]), !, findall(B, direction(B), Bs).
bins_of(F, Bs) :- memberchk(F, [ch_ratio, ratio_xy, ratio_yz, ratio_xz, obb_ratio12, obb_ratio13, obb_ratio23]), !,
    findall(B, ratiobin(B), Bs).
bins_of(_, Bs) :- findall(B, anglebin(B), Bs).

% The regions of table_1_60 three times over (past 60 bits: the chunked
% result), and one region of another frame (pairs across scenes fail).
long_list(Id, Rs, L) :-
    open_table(60, Id),
    segment(Id, Rs),
    open_table(120, Other),
    append([Rs, [r(Other, 1)], Rs, Rs], L).

:- begin_tests(feature_lines).

test(long_list_is_past_60_bits) :-
    long_list(_, Rs, L),
    length(Rs, N), N >= 20,
    length(L, K), K > 60.

test(region_lines_are_the_calls) :-
    long_list(_, _, L),
    region_features(Fs),
    forall(( member(F, Fs), bins_of(F, Bs), member(B, Bs) ),
           ( plocrl_feature_lines:region_line(F, B, L, Bits),
             G =.. [F, V, B],
             calls_line(L, V, plocrl_features:G, Expected),
             assertion(Bits == Expected) )).

% Lists of 59, 60, 61, 119, 120 and 121 regions: the lengths where the
% native result turns from one integer into chunks and gains a chunk.
test(lines_at_the_chunk_boundaries_are_the_calls) :-
    long_list(Id, _, L0),
    append(L0, L0, L1),
    obb_ratio12(r(Id, 1), B),
    angle(r(Id, 1), r(Id, 2), AB),
    forall(member(N, [59, 60, 61, 119, 120, 121]),
           ( length(L, N), append(L, _, L1),
             plocrl_feature_lines:region_line(obb_ratio12, B, L, Bits),
             calls_line(L, V, plocrl_features:obb_ratio12(V, B), Expected),
             assertion(Bits == Expected),
             plocrl_feature_lines:pair_line(angle, r(Id, 1), 2, AB, L, PBits),
             calls_line(L, W, plocrl_features:angle(W, r(Id, 1), AB), PExpected),
             assertion(PBits == PExpected) )).

test(some_region_line_is_not_empty) :-
    long_list(Id, _, L),
    obb_ratio12(r(Id, 1), B),
    plocrl_feature_lines:region_line(obb_ratio12, B, L, Bits),
    Bits /\ 1 =:= 1,
    Bits >> 60 =\= 0.

test(pair_lines_are_the_calls) :-
    long_list(Id, _, L),
    pair_features(Fs),
    forall(( member(F, Fs), bins_of(F, Bs), member(B, Bs),
             member(N, [1, 2, 5]), member(Side, [1, 2]) ),
           ( Fixed = r(Id, N),
             plocrl_feature_lines:pair_line(F, Fixed, Side, B, L, Bits),
             (   Side == 1 -> G =.. [F, Fixed, V, B] ; G =.. [F, V, Fixed, B] ),
             calls_line(L, V, plocrl_features:G, Expected),
             assertion(Bits == Expected) )).

test(pair_line_of_a_region_with_itself_is_clear) :-
    open_table(60, Id),
    angle(r(Id, 1), r(Id, 2), B),
    plocrl_feature_lines:pair_line(angle, r(Id, 1), 1, B, [r(Id, 1), r(Id, 2), r(Id, 1)], Bits),
    Bits == 2.

test(empty_list_gives_no_bits_even_for_a_bad_bin, [true(Bits-Bits2 == 0-0)]) :-
    open_table(60, Id),
    plocrl_feature_lines:region_line(obb_ratio12, not_a_bin, [], Bits),
    plocrl_feature_lines:pair_line(angle, r(Id, 1), 1, not_a_bin, [], Bits2).

test(errors_are_those_of_the_first_call) :-
    open_table(60, Id),
    Cases = [ obb_ratio12-not_a_bin-[r(Id, 1)],      % a bin of no type
              obb_ratio12-'0 ± 15'-[r(Id, 1)],       % a bin of the other type
              obb_ratio12-'2.0 ± 0.25'-[r(Id, 1), foo],
              obb_ratio12-'2.0 ± 0.25'-[r(Id, 1), _],
              obb_ratio12-'2.0 ± 0.25'-[r(Id, 1), r(Id, 9999)],
              obb_ratio12-'2.0 ± 0.25'-[r(no_such_scene_id, 1)],
              angle-not_a_bin-[r(Id, 2)],
              angle-'0 ± 15'-[r(Id, 2), r(Id, 9999)],
              angle-'0 ± 15'-[r(Id, 2), 7]
            ],
    forall(member(F-B-L, Cases),
           ( (   F == angle
             ->  outcome(plocrl_feature_lines:pair_line(F, r(Id, 1), 1, B, L, _), Line),
                 G =.. [F, r(Id, 1), V, B]
             ;   outcome(plocrl_feature_lines:region_line(F, B, L, _), Line),
                 G =.. [F, V, B]
             ),
             outcome(calls_line(L, V, plocrl_features:G, _), Calls),
             assertion(Line = error(_)),
             assertion(Line =@= Calls) )).

test(bad_fixed_region_raises_where_the_calls_would) :-
    open_table(60, Id),
    forall(( member(Fixed, [foo, _, r(Id, x), r(Id, 9999)]),
             member(L, [[r(Id, 2)], [bar], [r(Id, 2), r(Id, 3)]]),
             member(Side, [1, 2]) ),
           ( outcome(plocrl_feature_lines:pair_line(angle, Fixed, Side, '0 ± 15', L, _), Line),
             (   Side == 1 -> G = angle(Fixed, V, '0 ± 15') ; G = angle(V, Fixed, '0 ± 15') ),
             outcome(calls_line(L, V, plocrl_features:G, _), Calls),
             assertion(Line = error(_)),
             assertion(Line =@= Calls) )),
    plocrl_feature_lines:pair_line(angle, foo, 1, '0 ± 15', [], Bits),
    assertion(Bits == 0).

test(improper_lists_raise) :-
    open_table(60, Id),
    catch(plocrl_feature_lines:region_line(obb_ratio12, '2.0 ± 0.25', [r(Id, 1)|_], _), E1, true),
    assertion(E1 = error(instantiation_error, _)),
    catch(plocrl_feature_lines:region_line(obb_ratio12, '2.0 ± 0.25', [r(Id, 1)|x], _), E2, true),
    assertion(E2 = error(type_error(list, _), _)).

test(hook_offers_lines_for_binned_features) :-
    aleph:join_test_line(plocrl_features:angle(X, Y, '0 ± 15'), Y, L1),
    assertion(L1 == plocrl_feature_lines:pair_line(angle, X, 1, '0 ± 15')),
    aleph:join_test_line(plocrl_features:angle(X, Y, '0 ± 15'), X, L2),
    assertion(L2 == plocrl_feature_lines:pair_line(angle, Y, 2, '0 ± 15')),
    aleph:join_test_line(plocrl_features:ch_ratio(X, '2.0 ± 0.25'), X, L3),
    assertion(L3 == plocrl_feature_lines:region_line(ch_ratio, '2.0 ± 0.25')).

test(hook_declines_other_tests) :-
    \+ aleph:join_test_line(plocrl_features:angle(X, X, '0 ± 15'), X, _),   % the diagonal
    \+ aleph:join_test_line(plocrl_features:angle(X, _, _B), X, _),          % no bin constant
    \+ aleph:join_test_line(plocrl_features:ch_ratio(_, '2.0 ± 0.25'), _, _), % not the variable's
    \+ aleph:join_test_line(plocrl_features:n_of_parts(X, 3), X, _),
    \+ aleph:join_test_line(user:angle(X, _, '0 ± 15'), X, _).               % another module's angle/3

% The join asks the hook with the module the test's predicate comes from:
% a background that imports plocrl's angle/3 gets lines, one that defines
% its own angle/3 gets the calls in turn.
test(join_follows_the_import_to_the_hook) :-
    plocrl_lines_importer:use_module(library(plocrl)),
    aleph_join:line_maker(plocrl_lines_importer:angle(X, Y, '0 ± 15'), Y, L1),
    assertion(L1 == native(plocrl_feature_lines:pair_line(angle, X, 1, '0 ± 15'))),
    assertz(plocrl_lines_owner:angle(_, _, _)),
    aleph_join:line_maker(plocrl_lines_owner:angle(X, Y, '0 ± 15'), Y, L2),
    assertion(L2 == calls(plocrl_lines_owner:angle(X, Y, '0 ± 15'))).

:- end_tests(feature_lines).
