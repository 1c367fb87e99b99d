% The per-call cost of the cached lazy feature predicates, as the ILP
% engine's proofs pay it: 1e6 calls of angle/3 and obb_ratio12/2 on
% table_1_60 with the bin unbound and bound, and every ordered pair of the
% scene's regions through angle/3 and dr_xy/3 (a clause with two member/2
% literals and a pair feature). Times are CPU seconds minus the empty loop.
%
% Run from the checkout (release build):
%   swipl -p foreign=build/lib -p library=prolog -p library=aleph bench/bench_feature_calls.pl
:- use_module(library(plocrl)).
:- use_module(library(lists)).
:- use_module(bench_support).

:- initialization(main, main).

main :-
    bench_fresh_cache(_),
    bench_scene('uw-scenes/table_1/table_1_60_depth.png', [camera(kinect)], S),
    segment(S, Rs),
    length(Rs, NR),
    angle(r(S, 1), r(S, 2), A),
    obb_ratio12(r(S, 1), O),
    Count = 1000000,
    cpu_seconds(forall(between(1, Count, _), true), TLoop),
    bench('angle/3, bin unbound', TLoop, Count, forall(between(1, Count, _), angle(r(S, 1), r(S, 2), _))),
    bench('angle/3, bin bound', TLoop, Count, forall(between(1, Count, _), angle(r(S, 1), r(S, 2), A))),
    bench('obb_ratio12/2, bin unbound', TLoop, Count, forall(between(1, Count, _), obb_ratio12(r(S, 1), _))),
    bench('obb_ratio12/2, bin bound', TLoop, Count, forall(between(1, Count, _), obb_ratio12(r(S, 1), O))),
    Rounds = 100,
    NP is Rounds * NR * NR,
    cpu_seconds(forall(( between(1, Rounds, _), member(P, Rs), member(Q, Rs) ), true), TPairLoop),
    bench('angle/3, all pairs, bound', TPairLoop, NP,
          forall(( between(1, Rounds, _), member(P, Rs), member(Q, Rs) ), ignore(angle(P, Q, '90 ± 15')))),
    bench('dr_xy/3, all pairs, bound', TPairLoop, NP,
          forall(( between(1, Rounds, _), member(P, Rs), member(Q, Rs) ), ignore(dr_xy(P, Q, north)))),
    format('~D regions, ~D pairs x ~D rounds~n', [NR, NR*NR, Rounds]).

bench(What, TLoop, Count, Goal) :-
    cpu_seconds(Goal, T),
    Per is max(0, T - TLoop) * 1.0e9 / Count,
    format('~w~t~32|~0f ns/call~n', [What, Per]).
