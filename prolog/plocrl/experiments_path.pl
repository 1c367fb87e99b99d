:- module(plocrl_experiments_path, []).
:- autoload(library(filesex), [directory_file_path/3]).

/** <module> Where the experiment scaffolding lives: plocrl_experiments(Name)

The ablation, the leave-classes-out protocol and the baseline's
evaluation on a dataset are experiment scaffolding, no part of the
library: they live with the experiments, in experiments/lib beside
prolog/. Loading this module declares their path, so that after

    :- use_module(library(plocrl/experiments_path)).

`use_module(plocrl_experiments(ablation))` loads experiments/lib/ablation.pl
wherever library(plocrl) loads from: the checkout (the front end, the
tests, the benches) and an installed pack alike.
*/

:- multifile user:file_search_path/2.
user:file_search_path(plocrl_experiments, Dir) :-
    module_property(plocrl_experiments_path, file(F)),
    file_directory_name(F, Plocrl),
    file_directory_name(Plocrl, Prolog),
    file_directory_name(Prolog, Root),
    directory_file_path(Root, 'experiments/lib', Dir).
