:- module(test_catalogue, [test_catalogue/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(plocrl/catalogue)).
:- use_module(library(plocrl/experiment), [experiment_definition/3]).
:- use_module(library(plocrl/dataset), [load_datasets/2]).

/** <module> Tests of library(plocrl/catalogue) on the checkout's own files

Every experiment/2 fact of experiments/experiments.pl and every dataset of
experiments/datasets.pl is listed, every spec of specs/ once, each with
the first sentence of its comment.
*/

test_catalogue :-
    run_tests([catalogue]).

checkout(Root) :-
    module_property(test_catalogue, file(Here)),
    file_directory_name(Here, T1), file_directory_name(T1, T2),
    file_directory_name(T2, Root).

expected_description(experiment, embedded_kfold,
                     "Plain k-fold on the embedded frames, ignoring their PDIS folders.").
expected_description(dataset, uw_scenes_table_1,
                     "A cluttered desk (UW RGB-D Scenes, table_1): full frames with the dataset's own object boxes.").
expected_description(spec, config1,
                     "report Figure 7.1 configuration 1: no feature substitution (the basic version of PLOCRL).").
expected_description(spec, stairs_recursive,
                     "report section 7.3: the recursive description of stairs.").
% no comment of its own: what it names
expected_description(experiment, uw_config5, "dataset uw_objects, spec config5").

:- begin_tests(catalogue).

test(descriptions, [forall(expected_description(Kind, Name, Desc))]) :-
    catalogue(Es),
    memberchk(entry(Kind, Name, _, D), Es),
    assertion(D == Desc).

test(every_experiment_of_the_default_file) :-
    checkout(Root),
    directory_file_path(Root, 'experiments/experiments.pl', F),
    read_file_to_terms(F, Terms, []),
    findall(N, member(experiment(N, _), Terms), Names),
    assertion(length(Names, 6)),
    catalogue(Es),
    forall(member(N, Names),
           ( assertion(memberchk(entry(experiment, N, 'experiments/experiments.pl', _), Es)),
             experiment_definition(F, N, _) )).

test(every_dataset_and_its_file) :-
    checkout(Root),
    directory_file_path(Root, 'experiments/datasets.pl', F),
    load_datasets(F, DSs),
    catalogue(Es),
    forall(member(dataset(N, _), DSs),
           assertion(memberchk(entry(dataset, N, 'experiments/datasets.pl', _), Es))),
    assertion(memberchk(entry(dataset, sim_rescue, 'experiments/stairs.pl', _), Es)).

test(every_spec_once) :-
    checkout(Root),
    directory_file_path(Root, 'specs/*.b', P),
    expand_file_name(P, Fs),
    length(Fs, NF),
    catalogue(Es),
    findall(N, member(entry(spec, N, _, _), Es), Ns),
    assertion(length(Ns, NF)),
    sort(Ns, Sorted),
    assertion(length(Sorted, NF)),
    assertion(memberchk(tree9, Ns)).

:- end_tests(catalogue).
