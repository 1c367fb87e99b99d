:- module(test_aleph_proof_error, [test_aleph_proof_error/0]).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(library(aleph_proof_error), [proof_error/1]).

/** <module> Tests of aleph_proof_error: which background errors stop a run

On the problems of fixtures_proof_error: a domain error in a background
predicate counts as failure (ALEPH's behaviour), an error declared with
the hook aleph:propagate_error/1 stops induce/0 and sat/1 with that error,
and the same error undeclared counts as failure again. Also the
directives of an example file.
*/

test_aleph_proof_error :-
    run_tests([aleph_proof_error]).

:- prolog_load_context(directory, D),
   directory_file_path(D, fixtures_proof_error, F),
   retractall(fixture_dir(_)),
   assertz(fixture_dir(F)).
:- dynamic fixture_dir/1.

stem(Name, Stem) :-
    fixture_dir(D),
    directory_file_path(D, Name, Stem).

% The test switches the declaration on and off.
:- dynamic fatal/0.
:- multifile aleph:propagate_error/1.
aleph:propagate_error(error(existence_error(record, _), _)) :-
    fatal.

fatal_on :- retractall(fatal), assertz(fatal).
fatal_off :- retractall(fatal).

:- begin_tests(aleph_proof_error).

% weight(d, _) raises a domain error: d is not covered by the weight
% literal, so the clause that needs it excludes the negative d.
test(domain_error_counts_as_failure, [setup(fatal_on), cleanup(fatal_off)]) :-
    stem(errors, S),
    read_all(S),
    aleph_induce([], Theory),
    assertion(Theory =@= [(fine(A) :- shape(A, round), weight(A, heavy))]).

% A declared error stops the run: the negative e has no record.
test(declared_error_stops_induce,
     [setup(fatal_on), cleanup(fatal_off),
      throws(error(existence_error(record, e), _))]) :-
    stem(missing, S),
    read_all(S),
    aleph_induce([], _).

% The same error, undeclared, is failure: e is not covered.
test(undeclared_error_is_failure, [setup(fatal_off)]) :-
    stem(missing, S),
    read_all(S),
    aleph_induce([], Theory),
    assertion(Theory =@= [(fine(A) :- checked(A, round))]).

% Saturating a positive example whose record is missing raises too.
test(declared_error_stops_saturation,
     [setup(fatal_on), cleanup(fatal_off),
      throws(error(existence_error(record, e), _))]) :-
    stem(missing, B0), file_name_extension(B0, b, B),
    stem(missing_positive, F0), file_name_extension(F0, f, F),
    stem(missing, N0), file_name_extension(N0, n, N),
    read_all(B, F, N),
    sat(1).

test(proof_error_contract, [setup(fatal_on), cleanup(fatal_off)]) :-
    catch(proof_error(error(existence_error(record, x), ctx)), E, true),
    assertion(E == error(existence_error(record, x), ctx)),
    assertion(\+ proof_error(error(domain_error(a, b), _))),
    assertion(\+ proof_error(error(existence_error(procedure, f/1), _))).

% An example file's directive runs in the problem module; it is no example.
test(example_file_directive) :-
    stem(errors, B0), file_name_extension(B0, b, B),
    stem(directive, F0), file_name_extension(F0, f, F),
    stem(errors, N0), file_name_extension(N0, n, N),
    read_all(B, F, N),
    assertion(user:seen_directive(yes)),
    aleph_induce([], Theory),
    assertion(Theory =@= [(fine(A) :- shape(A, round), weight(A, heavy))]).

:- end_tests(aleph_proof_error).
