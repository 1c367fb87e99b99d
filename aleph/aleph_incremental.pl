:- module(aleph_incremental,
          [ induce_incremental/1    % -Theory
          ]).
:- use_module(library(lists), [member/2, append/3]).
:- op(700, xfx, because).             % the verdicts `overgeneral because not E` ...
:- op(600, fy, not).
:- use_module(aleph_settings).
:- use_module(aleph_state).
:- use_module(aleph_coverage, [install_theory/0, theory_bits/2, theory_covers/1, all_bits/2, reset_negative_hits/0]).
:- use_module(aleph_cover_loop, [learn_from/4, print_theory/0, theory_list/1, rule_cover/3]).
:- use_module(aleph_output, [say/2, pp_clause/1]).
:- use_module(aleph_run_state, [with_aleph_run/2]).
:- use_module(aleph_library, [aleph_subsumes/2]).

/** <module> induce_incremental: the cover loop driven by its user

ALEPH's rudimentary interactive learner, as its manual describes it
(and its transcript of the list-membership session shows): the
examples and the responses are read as Prolog terms (each ending with a
full stop) from the current input, so a file or a string stream may
stand in for the user.

  1. `[example]` asks for an example. `ok` takes the default: the
     example of the previous search, or before the first search the
     first positive the theory does not prove; another term is a new
     positive example (an existing one is taken as it is); `none` or
     end of file ends the session.
  2. The example is saturated and searched as by induce/0, against the
     positives the theory does not prove (and the example itself).
  3. `[clause]` asks about the clause C found (the current hypothesis
     meanwhile, so covers/0 and the like show it), until the answer is
     `none` or end of file, which go back to step 1:
     - `ok` adds C to the theory;
     - `prune` adds an integrity constraint so that no later search
       returns C or a clause C subsumes;
     - `overgeneral` adds a constraint so that no later search returns
       C or a clause that subsumes C;
     - `overgeneral because not E` adds E as a negative,
       `overspecific because E` adds E as a positive, and
       `overspecific` adds C itself when it is a ground fact (they take
       effect in the next search, from step 1);
     - any other term is run as a command (`covers`, `show(theory)`)
       and the question asked again; one that is not a command, or that
       fails or raises an error, is refused with a message.

The theory is printed at the end, as induce/0 prints it.
*/

%!  induce_incremental(-Theory) is det.
%
%   Runs the steps above until the input ends; Theory is the theory.
induce_incremental(Theory) :-
    problem_module(_),
    with_aleph_run(incremental, session),
    theory_list(Theory).

session :-
    clear_theory,
    install_theory,
    reset_negative_hits,
    (   example(pos, _, E0), \+ theory_covers(E0) -> Default = some(E0) ; Default = none ),
    examples(Default),
    install_theory,
    print_theory.

examples(Default) :-
    (   Default = some(D) -> say("[example] [default ~q]~n", [D]) ; say("[example] [default none]~n", []) ),
    read_term(T, [module(aleph_incremental)]),
    (   memberchk(T, [end_of_file, none])
    ->  true
    ;   T == ok, Default == none
    ->  true
    ;   (   T == ok -> Default = some(E) ; E = T ),
        (   callable(E), E \= (_ :- _)
        ->  example_id(E, Id),
            search_example(Id, C),
            responses(C),
            examples(some(E))
        ;   say("[not an example: ~q]~n", [E]),
            examples(Default)
        )
    ).

%   Step 2: the best clause for example Id (the example itself when no
%   clause is acceptable); the theory is left as it was.
search_example(Id, C) :-
    findall(C0-L, theory_clause(_, C0, L), Before),
    theory_bits(pos, TB), all_bits(pos, All),
    Pos is (All /\ \ TB) \/ (1 << Id),
    reset_negative_hits,                % the negatives may have grown
    learn_from(Id, Pos, _, C),
    restore_theory(Before),
    set_last_reduced(C),
    say("[clause]~n", []), pp_clause(C).

%   Step 3: the responses about clause C, until `none`.
responses(C) :-
    verdict(C, V),
    (   V == none
    ->  true
    ;   V == ok
    ->  (   theory_clause(_, C0, _), C0 =@= C
        ->  true
        ;   coverage_label(C, L), add_theory_clause(C, L), install_theory
        ),
        say("[added new clause]~n", []),
        responses(C)
    ;   V = constrain(Body)
    ->  add_constraint(Body),
        say("[added new constraint]~n", []),
        responses(C)
    ;   V = add(Type, E)
    ->  add_new_example(Type, E),
        say("[added new ~w example] [~q]~n", [Type, E]),
        responses(C)
    ).

coverage_label(C, l(P, N, 0, 0)) :-
    (   catch(rule_cover(C, P, N), _, fail) -> true ; P = 0, N = 0 ).

verdict(C, V) :-
    say("[response] [ok, prune, overgeneral, overgeneral because not E, overspecific, overspecific because E, a command, or none]~n", []),
    read_term(T, [module(aleph_incremental)]),
    (   answer(T, C, V0)
    ->  V = V0
    ;   command(T)
    ->  verdict(C, V)
    ;   say("[unknown verdict or command: ~q]~n", [T]),
        verdict(C, V)
    ).

answer(ok, _, ok).
answer(none, _, none).
answer(end_of_file, _, none).
answer(prune, C, constrain((hypothesis(H, B, _), aleph_incremental:subsumes_clause(C, (H :- B))))).
answer(overgeneral, C, constrain((hypothesis(H, B, _), aleph_incremental:subsumes_clause((H :- B), C)))).
answer(overgeneral because not E, _, add(neg, E)) :- callable(E).
answer(overspecific because E, _, add(pos, E)) :- callable(E), E \= (_ :- _).
answer(overspecific, C, add(pos, C)) :- C \= (_ :- _), ground(C).

%   Any other term is one of the engine's commands, run in its module.
command(T) :-
    callable(T),
    functor(T, N, A),
    current_predicate(aleph:N/A),
    catch(aleph:T, E, ( print_message(error, E), fail )), !.

%!  subsumes_clause(+General, +Specific) is semidet.
%
%   General theta-subsumes Specific: its head and each body literal map
%   to Specific's head and body literals under one substitution.
subsumes_clause(G, S) :-
    clause_lits(G, GH, GLs), clause_lits(S, SH, SLs),
    aleph_subsumes(['$head'(GH)|GLs], ['$head'(SH)|SLs]).   % head to head

clause_lits((H :- B), H, Ls) :- !, conj_list(B, Ls).
clause_lits(H, H, []).

conj_list(true, []) :- !.
conj_list((A, B), Ls) :- !, conj_list(A, L1), conj_list(B, L2), append(L1, L2, Ls).
conj_list(A, [A]).


example_id(E, Id) :-
    (   example(pos, Id0, E0), E0 =@= E
    ->  Id = Id0
    ;   add_new_example(pos, E),
        example_count(pos, Id)
    ).

%   A new positive is also one the proofs of a recursive target use, as
%   the positives read_all/1 read are.
add_new_example(Type, E) :-
    add_example(Type, E),
    (   Type == pos -> problem_module(M), assertz(M:'$aleph_pos'(E)) ; true ).

restore_theory(CLs) :-
    clear_theory,
    forall(member(C-L, CLs), add_theory_clause(C, L)),
    install_theory.
