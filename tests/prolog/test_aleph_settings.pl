/*  set/2 never keeps a setting silently that nothing reads: a name ALEPH
    does not have, or one of ALEPH's the engine does not implement set to
    another value than its default, is said with a warning.
*/
:- module(test_aleph_settings, []).
:- use_module(library(plunit)).
:- use_module(library(aleph)).

:- dynamic said/1.
:- multifile user:message_hook/3.
user:message_hook(aleph_setting(Kind, N, V), warning, _) :-
    assertz(said(Kind-N-V)).

said_by(Goal, Said) :-
    retractall(said(_)),
    call(Goal),
    findall(S, said(S), Said).

:- begin_tests(aleph_settings).

test(unknown_name_is_said) :-
    said_by(set(foo_bar, 1), Said),
    assertion(Said == [unknown-foo_bar-1]),
    setting(foo_bar, V), assertion(V == 1),
    noset(foo_bar).

test(not_implemented_is_said) :-
    said_by(set(portray_literals, true), Said),
    assertion(Said == [not_implemented-portray_literals-true]),
    said_by(set(tree_type, regression), Said2),
    assertion(Said2 == [not_implemented-tree_type-regression]),
    noset(portray_literals), noset(tree_type).

test(honoured_or_default_is_silent) :-
    said_by(( set(noise, 3), set(prune_tree, true), set(explore, false),
              set(tree_type, classification) ), Said),
    assertion(Said == []),
    noset(noise), noset(prune_tree).

:- end_tests(aleph_settings).
