/*  Shared fixtures of the engine's module tests (test_aleph_<module>.pl):
    the small problems in tests/prolog/aleph/<problem>/<problem>.{b,f,n},
    read without their trace, and scratch folders for files a test writes.
    Not a test file itself (tests/CMakeLists.txt globs test_*.pl only).
*/
:- module(aleph_fixtures,
          [ fixture_root/1,         % -Dir
            fixture_stem/2,         % +Problem, -Stem
            read_fixture/1,         % +Problem
            read_fixture/2,         % +Problem, +Settings
            quietly/1,              % :Goal
            output_of/2,            % :Goal, -String
            with_scratch_dir/2,     % -Dir, :Goal
            write_file/3,           % +Dir, +Name, +Text
            read_b_lines/2          % +Lines, -Result
          ]).
:- use_module(library(aleph)).
:- use_module(library(lists), [member/2]).
:- use_module(library(filesex), [directory_file_path/3, delete_directory_and_contents/1]).

:- meta_predicate quietly(0), output_of(0, -), with_scratch_dir(-, 0).

:- dynamic fixture_root/1.
:- prolog_load_context(directory, D),
   directory_file_path(D, aleph, F),
   retractall(fixture_root(_)),
   assertz(fixture_root(F)).

%!  fixture_root(-Dir) is det.
%
%   The folder of the fixture problems, tests/prolog/aleph.

%!  fixture_stem(+Problem, -Stem) is det.
%
%   The stem of a fixture problem (read_all/1's argument):
%   tests/prolog/aleph/P/P for Problem P, tests/prolog/aleph/D/N for D/N
%   (a folder of several problems, such as accumulate/flag).
fixture_stem(Dir/Name, Stem) :- !,
    fixture_root(R),
    format(atom(Stem), '~w/~w/~w', [R, Dir, Name]).
fixture_stem(Problem, Stem) :-
    fixture_root(R),
    format(atom(Stem), '~w/~w/~w', [R, Problem, Problem]).

%!  read_fixture(+Problem) is det.
%!  read_fixture(+Problem, +Settings) is det.
%
%   read_all/1 of the fixture without its output, then each Name=Value of
%   Settings set.
read_fixture(Problem) :-
    read_fixture(Problem, []).
read_fixture(Problem, Settings) :-
    fixture_stem(Problem, Stem),
    quietly(read_all(Stem)),
    forall(member(N=V, Settings), set(N, V)).

%!  quietly(:Goal) is semidet.
%
%   Goal once, its output discarded.
quietly(Goal) :-
    output_of(Goal, _).

%!  output_of(:Goal, -String) is semidet.
%
%   Goal once, and what it printed.
output_of(Goal, S) :-
    with_output_to(string(S), Goal).

%!  with_scratch_dir(-Dir, :Goal) is semidet.
%
%   Goal once with Dir a fresh folder, removed afterwards.
with_scratch_dir(Dir, Goal) :-
    tmp_file(aleph_test, Dir),
    make_directory(Dir),
    setup_call_cleanup(true, once(Goal), delete_directory_and_contents(Dir)).

%!  write_file(+Dir, +Name, +Text) is det.
%
%   Writes Text to the file Name in Dir.
write_file(Dir, Name, Text) :-
    directory_file_path(Dir, Name, Path),
    setup_call_cleanup(open(Path, write, S), write(S, Text), close(S)).

%!  read_b_lines(+Lines, -Result) is det.
%
%   read_all/1 of a .b file of Lines (and a .f of one positive, p(a)), in
%   a scratch folder; Result is `ok` or the error read_all/1 raised.
read_b_lines(Lines, Result) :-
    with_scratch_dir(Dir,
        ( directory_file_path(Dir, p, Stem),
          file_name_extension(Stem, b, B),
          setup_call_cleanup(open(B, write, S), forall(member(L, Lines), format(S, "~w~n", [L])), close(S)),
          write_file(Dir, 'p.f', "p(a).\n"),
          catch(( quietly(read_all(Stem)), Result = ok ), E, Result = E) )).
