:- module(plocrl_concepts,
          [ theory_concept/4,           % +Source, +Class, +Name, -Clauses
            write_concept/4             % +Source, +Class, +Name, +File
          ]).
:- autoload(library(error), [must_be/2, existence_error/2]).
:- autoload(library(lists), [member/2]).
:- autoload(library(apply), [maplist/3, include/3]).
:- use_module(library(plocrl/classify), [load_theory/2, theory_rules/2, theory_libraries/2]).
:- use_module(library(plocrl/results), [write_file_atomically/2]).

/** <module> Knowledge accumulation: a learned class as background for the next problem

Relational learning can use what it learned before (the report's 7.2
conclusion): a theory of one class becomes a predicate of the background
knowledge of the next problem. A theory's clauses `class(Class, S) :-
Body` become `Name(S) :- Body`, written to a Prolog file with the
libraries the theory needs, so that a spec loads it with

    :- consult(ball_like).
    :- modeb(1, ball_like(+region_set)).
    :- determination(class/2, ball_like/1).

(the engine reads a consulted plain file into each problem, so every
class's problem may load it). In the engine's own form a learned theory
is already such a file (`write_rules/1`); the test problem in
tests/prolog/aleph/accumulate learns `dot/1` first and then `flag/1`,
which needs more literals than its clause length allows without it.
*/

%!  theory_concept(+Source, +Class, +Name, -Clauses) is det.
%
%   The clauses of Class in the theory Source (anything
%   load_theory/2 takes: a theory file, a result file, a trial folder),
%   with the head `class(Class, S)` renamed `Name(S)`.
%   @error existence_error(class_rules, Class) when Source has none.
theory_concept(Source, Class, Name, Clauses) :-
    must_be(atom, Class), must_be(atom, Name),
    load_theory(Source, Theory),
    theory_rules(Theory, Rules),
    findall(C, ( member(rule(_, Class, Clause, _, _), Rules), renamed(Clause, Name, C) ),
            Clauses),
    (   Clauses == [] -> existence_error(class_rules, Class) ; true ).

renamed((class(_, S) :- B), Name, (H :- B)) :- !, H =.. [Name, S].
renamed(class(_, S), Name, H) :- H =.. [Name, S].

%!  write_concept(+Source, +Class, +Name, +File) is det.
%
%   Writes theory_concept/4's clauses to File (atomically), after a
%   use_module directive for each library the theory's experiment loads.
write_concept(Source, Class, Name, File) :-
    must_be(atom, File),
    theory_concept(Source, Class, Name, Clauses),
    theory_libraries(Source, Libs),
    write_file_atomically(File, concept_text(Source, Class, Name, Libs, Clauses)).

concept_text(Source, Class, Name, Libs, Clauses, S) :-
    format(S, "% ~q: the rules of ~q learned in ~q.~n", [Name, Class, Source]),
    format(S, ":- use_module(library(plocrl)).~n:- use_module(library(lists), [member/2]).~n", []),
    forall(member(L, Libs), format(S, ":- use_module(~q).~n", [L])),
    nl(S),
    forall(member(C, Clauses), portray_clause(S, C)).
