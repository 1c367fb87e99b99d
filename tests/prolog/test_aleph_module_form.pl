/*  ALEPH's one-file module form (aleph/aleph_module_form.pl): a file with
    :- aleph., its background between begin_bg and end_bg and its examples
    between begin_in_pos/end_in_pos and begin_in_neg/end_in_neg, consulted
    as any Prolog file, is the current problem; it learns the theory the
    three-file form of the same problem learns
    (tests/prolog/aleph/animals_module/animals.pl against ../animals).
*/
:- module(test_aleph_module_form, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).

fixture(Rel, Path) :-
    module_property(test_aleph_module_form, file(Here)),
    file_directory_name(Here, D),
    directory_file_path(D, Rel, Path).

quietly(G) :- with_output_to(string(_), G).

:- begin_tests(aleph_module_form).

test(same_theory_as_the_three_file_form) :-
    fixture('aleph/animals/animals', Stem),
    quietly(( read_all(Stem), induce(T3) )),
    fixture('aleph/animals_module/animals.pl', File),
    quietly(( load_files(File, [if(true)]), induce(T1) )),
    assertion(T1 =@= T3),
    assertion(T1 = [(class(_, mammal) :- has_milk(_))|_]).

test(examples_and_settings_are_the_problems) :-
    fixture('aleph/animals_module/animals.pl', File),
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
    begin_bg, end_bg, begin_in_pos, end_in_pos, begin_in_neg, end_in_neg.

:- end_tests(aleph_module_form).
