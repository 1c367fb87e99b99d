:- module(aleph_abduce,
          [ abduce_induce/1,        % -Theory
            background_covers/1,    % +Example
            abductive_explanation/3 % +Goal, +Max, -Atoms
          ]).
:- use_module(library(solution_sequences), [limit/2]).
:- use_module(library(lists), [member/2, append/2, append/3, nth1/3, reverse/2]).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(apply), [partition/4]).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_coverage, [install_theory/0, bounded_once/1]).
:- use_module(aleph_cover_loop, [induce/1 as cover_induce]).
:- use_module(aleph_subproblem, [with_subproblem/5]).
:- use_module(aleph_output, [say/2, pp_clause/1, write_cmatrix/1]).

/** <module> Abduction: learning the abducible predicates an example needs

As the ALEPH manual describes abductive learning: the examples are of a
predicate the background defines (`uncle(X, Y) :- brother(X, Z),
parent(Z, Y)`), in terms of predicates declared `abducible/1` whose
definitions are missing or incomplete (`parent/2`). With `set(abduce,
true)`, induce/0 then:

  1. explains each positive the background cannot prove by ground
     atoms of abducible predicates, at most `max_abducibles` of them:
     proofs in which an abducible literal the background does not prove
     may be assumed once its arguments are bound. Every explanation of
     the fewest atoms is kept (at most 100 per example);
  2. explains each negative the same way: the atoms of its explanations
     that no positive's explanation assumes are negatives of their
     predicate (assuming them would prove a negative);
  3. generalises the atoms: the cover loop on each abducible predicate
     that has a head mode (aleph_subproblem), the positives' atoms its
     positives, its body predicates those of its determinations (or of
     the examples' predicate's, but itself), gives candidate clauses (and ground facts where nothing
     generalises); an abducible without a head mode has its atoms as
     candidates;
  4. selects among the candidates greedily, as ALEPH selects the best
     generalisation overall: the candidate that makes the background
     prove the most positives not proved yet, without proving more
     negatives than `noise`, joins the theory, until none adds one;
  5. adds the selected clauses to the background and to the theory and
     prints the theory and how many of the examples the background
     proves now; test/4 counts an example the background proves
     (background_covers/1).

Explanations are proved by a small meta-interpreter over the
background's clauses (built-in and library predicates are called), at
most 64 levels deep, each call bounded as every proof is.
*/

%!  abduce_induce(-Theory) is det.
%
%   The steps above; Theory is the selected clauses of the abducibles.
%   @error existence_error(abducible, any) without an abducible/1.
abduce_induce(Theory) :-
    problem_module(M),
    (   abducible_(_) -> true
    ;   throw(error(existence_error(abducible, any), _))
    ),
    forget_previous,
    setting(max_abducibles, Max),
    findall(E, example(pos, _, E), Pos),
    findall(E, example(neg, _, E), Neg),
    findall(A, ( member(E, Pos), explanations(M, E, Max, Xs), member(As, Xs), member(A, As) ), PAs0),
    sort(PAs0, PAs),
    findall(A, ( member(E, Neg), explanations(M, E, Max, Xs), member(As, Xs), member(A, As),
                 \+ memberchk(A, PAs) ), NAs0),
    sort(NAs0, NAs),
    length(PAs, NP),
    say("[abduced] [~w atoms]~n", [NP]),
    (   setting(verbose, V), V >= 2 -> forall(member(A, PAs), say("~q.~n", [A])) ; true ),
    findall(Cs, ( abducible_(P), candidates(P, PAs, NAs, Cs) ), Css),
    append(Css, Cands),
    length(Cands, NC),
    say("[candidate generalisations] [~w]~n", [NC]),
    setting(noise, Noise),
    select_greedily(Cands, M, Pos, Neg, Noise, Theory),
    clear_theory,
    forall(member(C, Theory), add_theory_clause(C, l(0, 0, 0, 0))),
    install_theory,
    say("~n[theory]~n~n", []),
    forall(member(C, Theory), ( pp_clause(C), say("~n", []) )),
    proved(M, Pos, TP), proved(M, Neg, FP),
    length(Pos, P), length(Neg, N),
    FN is P - TP, TN is N - FP,
    say("[Training set performance]~n", []),
    write_cmatrix([TP, FP, FN, TN]),
    say("[Training set summary] [[~w,~w,~w,~w]]~n", [TP, FP, FN, TN]).

%   Step 4. The background holds the clauses selected so far (asserted
%   into M); a candidate is tried by asserting it, counting, and erasing.
select_greedily(Cands, M, Pos, Neg, Noise, Theory) :-
    exclude_proved(Pos, M, Left),
    proved(M, Neg, FP0),
    greedy(Cands, M, Left, Neg, Noise, FP0, Theory).

greedy(_, _, [], _, _, _, []) :- !.
greedy(Cands, M, Left, Neg, Noise, FP0, Theory) :-
    findall(G-I, ( nth1(I, Cands, C),
                   with_clause(M, C, proved(M, Left, G)),
                   G > 0 ), Gains0),
    sort(1, @>=, Gains0, Gains),
    (   member(_-I, Gains),
        nth1(I, Cands, C),
        with_clause(M, C, proved(M, Neg, FP)),
        FP - FP0 =< Noise
    ->  M:assertz(C, Ref),
        remember_asserted(Ref),
        exclude_proved(Left, M, Left1),
        Theory = [C|Rest],
        greedy(Cands, M, Left1, Neg, Noise, FP, Rest)
    ;   Theory = []
    ).

%   The clauses a run added to the background go at the start of the
%   next, so that induce gives the same theory again.
forget_previous :-
    (   command_result(abduced_refs, Refs)
    ->  forall(member(R, Refs), catch(erase(R), _, true))
    ;   true
    ),
    set_command_result(abduced_refs, []).

remember_asserted(Ref) :-
    command_result(abduced_refs, Refs),
    set_command_result(abduced_refs, [Ref|Refs]).

with_clause(M, C, Goal) :-
    setup_call_cleanup(M:assertz(C, Ref), once(Goal), erase(Ref)).

exclude_proved([], _, []).
exclude_proved([E|Es], M, Left) :-
    (   bounded_once(M:E) -> Left = Left1 ; Left = [E|Left1] ),
    exclude_proved(Es, M, Left1).

%!  background_covers(+Example) is semidet.
%
%   With abduction on (`abduce` true and an abducible/1), Example is
%   proved by the background, which holds the learned clauses of the
%   abducibles: test/4 counts it, as ALEPH proves examples with the
%   background and the theory together.
background_covers(E) :-
    setting(abduce, true),
    abducible_(_),
    problem_module(M),
    bounded_once(M:E).

proved(M, Es, N) :-
    aggregate_all(count, ( member(E, Es), bounded_once(M:E) ), N).

%   The fewest atoms (at most Max) that explain E; [] when the background
%   proves it; fails when nothing does.
explanation(M, E, Max, As) :-
    between(0, Max, K),
    abductive_explanation_(M, E, K, As), !.

%   Every explanation of E of the fewest atoms (at most 100 of them, each
%   a sorted list); [] when nothing explains E.
explanations(M, E, Max, Xs) :-
    (   explanation(M, E, Max, As0)
    ->  length(As0, K),
        findall(As, limit(100, ( abductive_explanation_(M, E, K, As1),
                                 msort(As1, As) )), Xs0),
        sort(Xs0, Xs)
    ;   Xs = []
    ).

%!  abductive_explanation(+Goal, +Max, -Atoms) is semidet.
%
%   Atoms: the fewest ground atoms of abducible predicates, at most Max,
%   that with the current problem's background prove Goal.
abductive_explanation(G, Max, As) :-
    problem_module(M),
    explanation(M, G, Max, As).

abductive_explanation_(M, G, K, As) :-
    solve(G, M, K, 64, [], As0),
    reverse(As0, As).


solve(true, _, _, _, D, D) :- !.
solve((A, B), M, K, L, D0, D) :- !,
    solve(A, M, K, L, D0, D1),
    solve(B, M, K, L, D1, D).
solve((A ; B), M, K, L, D0, D) :- !,
    (   solve(A, M, K, L, D0, D) ; solve(B, M, K, L, D0, D) ).
solve(\+ A, M, _, L, D, D) :- !,
    \+ solve(A, M, 0, L, D, _).
solve(_, _, _, 0, _, _) :- !, fail.
solve(G, M, K, _, D0, D) :-
    functor(G, N, A),
    abducible_(N/A), !,
    (   member(G, D0), D = D0
    ;   current_predicate(M:N/A), catch(call_bounded(M, G), _, fail), D = D0
    ;   ground(G), \+ memberchk(G, D0),
        length(D0, ND), ND < K,
        D = [G|D0]
    ).
solve(G, M, K, L, D0, D) :-
    predicate_property(M:G, dynamic),
    \+ predicate_property(M:G, imported_from(_)), !,
    L1 is L - 1,
    clause(M:G, B),
    solve(B, M, K, L1, D0, D).
solve(G, M, _, _, D, D) :-
    catch(call_bounded(M, G), _, fail).

call_bounded(M, G) :-
    setting(proof_inferences, I),
    call_with_inference_limit(M:G, I, R),
    R \== inference_limit_exceeded.

%   Step 3: the cover loop on the abducible N/A (when it has a head mode).
candidates(N/A, PAs, NAs, Cs) :-
    mode_decl(head, R, T, N/A), !,
    partition(is_of(N/A), PAs, Pos, _),
    partition(is_of(N/A), NAs, Neg, _),
    Pos \== [],
    abducible_determinations(N/A, Dets),
    with_subproblem(modeh(R, T), Dets, Pos, Neg,
                    with_output_to(string(_),          % candidates, not the theory
                                   with_settings([verbose=0], cover_induce(Cs)))).
candidates(N/A, PAs, _, Cs) :-
    partition(is_of(N/A), PAs, Cs, _).

%   The abducible's own determinations, or else those of the examples'
%   predicate (the observations), but for the abducible itself.
abducible_determinations(P, Dets) :-
    findall(P-B, determination_(P, B), Dets0),
    (   Dets0 \== [] -> Dets = Dets0
    ;   example(pos, _, E), functor(E, EN, EA)
    ->  findall(P-B, ( determination_(EN/EA, B), B \== P ), Dets)
    ;   Dets = []
    ).

is_of(N/A, T) :- functor(T, N, A).
