:- module(aleph_lazy,
          [ lazy_consts/8           % +Bottom, +M, +Lits, +Id, +LC0, +Pos, +Neg, -LC
          ]).
:- set_prolog_flag(optimise, true).   % arithmetic compiled to VM code (this file only)
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(library(lists), [member/2, append/3, nth1/3]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(aleph_state).
:- use_module(aleph_refine, [child_parts/7]).
:- use_module(aleph_coverage, [bounded_once/1]).
:- use_module(aleph_proof_error, [proof_error/1]).
:- use_module(aleph_margin, [threshold_between/3]).
:- use_module(aleph_goals, [list_conj/2]).

/** <module> Lazy evaluation: constants computed from the examples

A literal of a predicate declared with lazy_evaluate/1, such as
`gteq(+number, #number)`, is not called during saturation: its constant
is left open. When the search adds it to a clause, the constant is chosen
here from the values its input takes on the examples the clause so far
covers.
*/

%!  lazy_consts(+Bottom, +Module, +Lits, +NewId, +LC0, +PosSet, +NegSet, -LC) is semidet.
%
%   Lits is the clause before literal NewId is added.
%
%   When literal NewId is lazily evaluated, finds its constant from the
%   values its input takes on the examples the clause so far covers: the
%   threshold that separates the covered positives from the covered
%   negatives best, among the positives' values and the midpoints between
%   neighbouring values of all covered examples; of equal separations the
%   one with fewer negatives, then a midpoint wins, so that the threshold
%   stays within the noise bound and keeps a margin to the nearest
%   example instead of sitting on one positive's own value (ALEPH takes
%   the value). Fails when there is no value.
lazy_consts(Bottom, _, _, Id, LC, _, _, LC) :-
    Bottom = bottom(_, _, _, _, Arr),
    arg(Id, Arr, lit(_, _, _, _, _, [])), !.
lazy_consts(Bottom, M, Lits, Id, LC0, PSet, NSet, [Id-Ks|LC0]) :-
    Bottom = bottom(_, _, _, _, Arr),
    arg(Id, Arr, lit(_, _, _, _, _, [_, _|_])), !,
    child_parts(Bottom, Lits, Id, LC0, H, Goals, G),
    list_conj(Goals, Prefix),
    first_instances(M, pos, PSet, H, Prefix, G, PIs),
    PIs = [G1|_],
    functor(G1, N, A),
    (   positive_only_(N/A) -> NIs = [] ; first_instances(M, neg, NSet, H, Prefix, G, NIs) ),
    G1 =.. [_|Args1],
    value_lists(Args1, 1, PIs, NIs, CallArgs, Ks),
    Call =.. [N|CallArgs],
    catch(bounded_once(M:Call), Err, ( proof_error(Err), fail )),
    ground(Ks).
lazy_consts(Bottom, M, Lits, Id, LC0, PSet, NSet, [Id-[K]|LC0]) :-
    child_parts(Bottom, Lits, Id, LC0, H, Goals, G),
    list_conj(Goals, Prefix),
    Bottom = bottom(_, _, _, _, Arr),
    arg(Id, Arr, lit(_, _, _, _, _, Cs)),
    Cs = [_],                               % one constant: a threshold
    example_values(M, pos, PSet, H, Prefix, G, PV),
    example_values(M, neg, NSet, H, Prefix, G, NV),
    findall(V, ( member(_-Gs, PV), member(G1-_, Gs), input_value(G1, V) ), Vs0),
    sort(Vs0, PCands),
    PCands \== [],
    findall(V, ( member(_-Gs, NV), member(G1-_, Gs), input_value(G1, V) ), NVs0),
    append(Vs0, NVs0, All0),
    sort(All0, All),
    midpoints(All, Mids),
    append(Mids, PCands, Cands),
    best_threshold(M, Cands, PV, NV, K).

%   A literal with several `#` places is called as ALEPH calls a lazily
%   evaluated literal: each input place bound to [PosValues, NegValues],
%   the values it takes on the covered positives and negatives (the
%   first solution of the clause so far on each; NegValues [] for a
%   predicate declared positive_only/1), each `#` place unbound; its
%   first solution gives the constants, in place order. The
%   background's own definition computes them (a line fitted to the
%   values, say).
first_instances(M, Type, Set, H, Prefix, G, Is) :-
    examples_array(Type, Arr),
    findall(G1,
            ( member(Id, Set), arg(Id, Arr, E),
              copy_term(H-Prefix-G, E-P1-G1),
              bounded_once(M:P1) ),
            Is).

value_lists([], _, _, _, [], []).
value_lists([A|As], I, PIs, NIs, [C|Cs], Ks) :-
    (   var(A)
    ->  C = K, Ks = [K|Ks1]
    ;   findall(V, ( member(G, PIs), arg(I, G, V) ), PV),
        findall(V, ( member(G, NIs), arg(I, G, V) ), NV),
        C = [PV, NV], Ks = Ks1
    ),
    I1 is I + 1,
    value_lists(As, I1, PIs, NIs, Cs, Ks1).

%   The thresholds between neighbouring example values: first in the
%   candidate list, so that of equal scores the one with a margin wins
%   (it covers what the value beside it covers).
midpoints([A, B|Vs], [T|Ts]) :- !,
    threshold_between(A, B, T),
    midpoints([B|Vs], Ts).
midpoints(_, []).

%   For each example of Set the clause so far covers: up to 20 instances
%   G1-C of the lazy literal after proving the prefix (C its constant place).
example_values(M, Type, Set, H, Prefix, G, Values) :-
    examples_array(Type, Arr),
    findall(Id-Gs,
            ( member(Id, Set), arg(Id, Arr, E),
              (   bounded_once(findall(G1-C1,
                                       ( copy_term(H-Prefix-G, E-P1-G1),
                                         limit(20, M:P1),
                                         term_variables(G1, [C1]) ),
                                       Gs))
              ->  true
              ;   Gs = []
              ),
              Gs \== [] ),
            Values).

input_value(G, V) :-
    G =.. [_|Args],
    member(V, Args), number(V).

%   Most positives minus negatives; of equal differences the one with
%   fewer negatives (a clause within the noise bound rather than one
%   beyond it: ALEPH's numbers/ineq example, where 2.5 and 7 both keep
%   three more positives than negatives), then the first candidate.
best_threshold(M, Cands, PV, NV, K) :-
    findall(k(S, N, I)-C,
            ( nth1(I, Cands, C),
              count_true(M, PV, C, P), count_true(M, NV, C, N),
              S is -(P - N) ),
            Scored),
    keysort(Scored, [_-K|_]).

count_true(M, Vals, C, N) :-
    aggregate_all(count,
                  ( member(_-Gs, Vals),
                    once(( member(G-CV, Gs), \+ \+ ( CV = C, catch(M:G, Err, proof_error(Err)) ) )) ),
                  N).


