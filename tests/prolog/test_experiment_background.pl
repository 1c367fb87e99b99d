:- module(test_experiment_background, [test_experiment_background/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(filesex)).
:- use_module(library(plocrl)).
:- use_module(library(plocrl/experiment)).
:- use_module(library(plocrl/support), [object_regions/3]).

/** <module> The runner with background(drop) (lever 1 of the ablation)

The tiny real experiment of tests/prolog/fixtures_runner prepared with
background(drop): each example's region set is exactly what
library(plocrl/support)'s object_regions/3 keeps of its scene's regions,
a proper subset for some scenes; the experiment meaning records the
option, so a folder made with background(keep) is not resumed as drop.
*/

test_experiment_background :-
    run_tests([experiment_background]).

tiny(Out, Extra, experiment(tiny_bg, Os)) :-
    module_property(test_experiment_background, file(Here)),
    file_directory_name(Here, Dir),
    directory_file_path(Dir, 'fixtures_runner/experiments.pl', F),
    experiment_definition(F, tiny, experiment(tiny, Os0)),
    append(Os0, [out(Out)|Extra], Os).

fresh_dir(D) :- tmp_file(plocrl_background, D), make_directory(D).
remove_dir(D) :- catch(delete_directory_and_contents(D), _, true).

:- begin_tests(experiment_background).

test(examples_are_object_regions, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    tiny(D, [background(drop)], Exp),
    experiment_prepare(Exp, [threads(2), precompute(false)], Prep),
    experiment_prepared(Prep, examples, Es),
    length(Es, 12),
    forall(member(example(Id, _, Rs), Es),
           ( segment(Id, All),
             object_regions(Id, All, Os),
             assertion(Rs == Os),
             assertion(subtract_ok(Rs, All)) )),
    % the support or background is left out of at least one crop
    aggregate_all(count, ( member(example(Id, _, Rs), Es), segment(Id, All),
                           length(Rs, A), length(All, B), A < B ), Fewer),
    assertion(Fewer > 0),
    directory_file_path(D, 'experiment.pl', MF),
    read_file_to_terms(MF, [Meaning], []),
    assertion(arg(9, Meaning, [background(drop)])).

test(keep_folder_not_resumed_as_drop, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                                       error(permission_error(resume, _, _), _)]) :-
    tiny(D, [], Keep),
    experiment_prepare(Keep, [threads(2), precompute(false)], _),
    tiny(D, [background(drop)], Drop),
    experiment_prepare(Drop, [threads(2), precompute(false)], _).

test(bad_background, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                      error(type_error(oneof([keep, drop]), away), _)]) :-
    tiny(D, [background(away)], Exp),
    experiment_prepare(Exp, [threads(1), precompute(false)], _).

:- end_tests(experiment_background).

subtract_ok(Sub, All) :- forall(member(X, Sub), memberchk(X, All)).
