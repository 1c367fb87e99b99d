/*  ALEPH's one-file module form (aleph/aleph_module_form.pl): a file with
    :- aleph., its background between begin_bg and end_bg and its examples
    between begin_in_pos/end_in_pos and begin_in_neg/end_in_neg, consulted
    as any Prolog file, is the current problem; it learns the theory the
    three-file form of the same problem learns (tests/prolog/aleph/animals,
    written out in the module form by the test).
*/
:- module(test_aleph_module_form, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).
:- use_module(library(lists)).
:- use_module(library(apply)).

fixture(Rel, Path) :-
    module_property(test_aleph_module_form, file(Here)),
    file_directory_name(Here, D),
    directory_file_path(D, Rel, Path).

quietly(G) :- with_output_to(string(_), G).

%   The animals problem as one module-form file: the .b file's directives
%   at the top (with aleph_set/2 for a setting), its clauses between
%   begin_bg and end_bg, the .f and .n files' examples in their sections.
module_form_file(File) :-
    fixture('aleph/animals/animals', Stem),
    op(500, fy, test_aleph_module_form:(#)),
    maplist(problem_terms(Stem), [b, f, n], [Bs, Pos, Neg]),
    partition(is_directive, Bs, Directives, Background),
    tmp_file(animals_module, Base), file_name_extension(Base, pl, File),
    setup_call_cleanup(
        open(File, write, S),
        ( forall(member(T, [(:- use_module(library(aleph))), (:- aleph), (:- aleph_set(i, 2))
                           | Directives]),
                 portray_clause(S, T)),
          section(S, begin_bg, Background, end_bg),
          section(S, begin_in_pos, Pos, end_in_pos),
          section(S, begin_in_neg, Neg, end_in_neg) ),
        close(S)).

problem_terms(Stem, Ext, Terms) :-
    file_name_extension(Stem, Ext, F),
    read_file_to_terms(F, Terms, [module(test_aleph_module_form)]).

is_directive((:- _)).

section(S, Begin, Terms, End) :-
    portray_clause(S, (:- Begin)),
    forall(member(T, Terms), portray_clause(S, T)),
    portray_clause(S, (:- End)).

:- begin_tests(aleph_module_form).

test(same_theory_as_the_three_file_form) :-
    fixture('aleph/animals/animals', Stem),
    quietly(( read_all(Stem), induce(T3) )),
    module_form_file(File),
    quietly(( load_files(File, [if(true)]), induce(T1) )),
    assertion(T1 =@= T3),
    assertion(T1 = [(class(_, mammal) :- has_milk(_))|_]).

test(examples_and_settings_are_the_problems) :-
    module_form_file(File),
    quietly(load_files(File, [if(true)])),
    aleph_state:example_count(pos, P), aleph_state:example_count(neg, N),
    assertion(P-N == 15-45),
    aleph_setting(i, I), assertion(I == 2),
    % the background is the problem's, not the file's module
    aleph_state:problem_module(M),
    assertion(M:a(dog, hair, 4, yes, no, yes, no, land)),
    assertion(\+ current_predicate(test_aleph_module_form:a/8)),
    assertion(\+ current_predicate(user:a/8)).

test(aleph_set_at_the_top_level) :-
    aleph_set(noise, 3),
    aleph_setting(noise, V),
    assertion(V == 3),
    noset(noise).

test(section_directives_at_the_top_level_do_nothing) :-
    module_form_file(File),
    quietly(load_files(File, [if(true)])),
    aleph_state:problem_module(M0),
    begin_bg, end_bg, begin_in_pos, end_in_pos, begin_in_neg, end_in_neg,
    % the problem is the one loaded, its examples all there
    aleph_state:problem_module(M), assertion(M == M0),
    aleph_state:example_count(pos, P), assertion(P == 15).

:- end_tests(aleph_module_form).
