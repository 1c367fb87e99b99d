/*  swipl -p foreign=BUILD/lib -p library=prolog -p library=aleph \
          bench/bench_join.pl RUN_DIR [TRIAL] [CLASS ...]

    The element join (aleph/aleph_join.pl) against the compiled-clause
    proof of goal groups, on the jobs of one trial of a learning run
    already on disk (RUN_DIR: the --out folder of `./plocrl learn
    --experiment uw_config5`, whose trial_T/CLASS/ folders hold each job's
    example files). TRIAL defaults to 1, the classes to all of that trial.

    The features of the trial's region sets are computed first, so both
    ways find them in memory; then every job is learned with
    element_join=false, then every job with element_join=true (each way
    in turn keeps its group cache across the jobs, as a learning run
    does), with the spec and settings of uw_config5 (specs/config5.b,
    noise 10). Prints per job the CPU seconds of each way, their ratio,
    the clauses counted and whether the two theories are the same (they
    must be: the join is exact). Figures only; nothing passes or fails on
    time. Measured in CPU time (the machine is shared).
*/
:- initialization(main, main).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate), [aggregate_all/3]).
:- use_module(library(filesex), [directory_file_path/3]).
:- use_module(library(plocrl)).
:- use_module(library(aleph)).
:- use_module(library(plocrl/experiment)).

main(Argv) :-
    (   Argv = [Dir|Rest], exists_directory(Dir)
    ->  true
    ;   format(user_error, "usage: bench_join.pl RUN_DIR [TRIAL] [CLASS ...]~n", []),
        halt(2)
    ),
    (   Rest = [TA|Classes0], atom_number(TA, Trial) -> true
    ;   Trial = 1, Classes0 = []
    ),
    format(atom(TDir), '~w/trial_~w', [Dir, Trial]),
    (   Classes0 == []
    ->  directory_files(TDir, Fs),
        findall(C, ( member(C, Fs), C \== '.', C \== '..',
                     directory_file_path(TDir, C, CD), exists_directory(CD) ), Cs0),
        msort(Cs0, Classes)
    ;   Classes = Classes0
    ),
    directory_file_path(Dir, 'scenes.pl', Manifest),
    % every scene stays in memory, as in the learning run (an LRU smaller
    % than the data set recomputes evicted scenes' features)
    aggregate_all(count, file_terms(Manifest, _), NScenes),
    plocrl_cache_statistic(capacity, Cap),
    (   NScenes > Cap -> plocrl_set_cache_size(NScenes) ; true ),
    load_scene_manifest(Manifest),
    absolute_file_name('specs/config5.b', Spec, [access(read)]),
    warm(TDir, Spec, WarmCpu),
    format("trial ~w of ~w: ~w jobs; features computed first (~2f s CPU)~n~n",
           [Trial, Dir, Classes, WarmCpu]),
    maplist(job(Spec, TDir, false), Classes, Old),
    aleph_join_stats(S0),
    maplist(job(Spec, TDir, true), Classes, New),
    aleph_join_stats(S1),
    format("~w~t~14| ~t~w~26| ~t~w~38| ~t~w~46| ~t~w~56| ~w~n",
           [job, 'compiled (s)', 'join (s)', ratio, clauses, theory]),
    maplist(row, Classes, Old, New),
    foldl([r(_, C0, _), A0, A]>>(A is A0 + C0), Old, 0, T0),
    foldl([r(_, C1, _), B0, B]>>(B is B0 + C1), New, 0, T1),
    Ratio is T0 / max(T1, 0.001),
    format("~w~t~14| ~t~2f~26| ~t~2f~38| ~t~2f~46|~n", [total, T0, T1, Ratio]),
    S0 = join(P0, F0, Tb0, L0), S1 = join(P1, F1, Tb1, L1),
    P is P1 - P0, F is F1 - F0, Tb is Tb1 - Tb0, L is L1 - L0,
    format("~njoin: ~D group proofs, ~D left to the compiled clause, ~D tables, ~D lines made~n",
           [P, F, Tb, L]).

row(C, r(T0, C0, N0), r(T1, C1, N1)) :-
    Ratio is C0 / max(C1, 0.001),
    (   N0 == N1, length(T0, K), length(T1, K), maplist(=@=, T0, T1)
    ->  Same = same ; Same = 'DIFFERENT'
    ),
    format("~w~t~14| ~t~2f~26| ~t~2f~38| ~t~2f~46| ~t~D~56| ~w~n",
           [C, C0, C1, Ratio, N1, Same]).

%   r(Theory, Cpu, Clauses) of one job with element_join EJ.
job(Spec, TDir, EJ, Class, r(Theory, Cpu, Clauses)) :-
    directory_file_path(TDir, Class, D),
    format(atom(FF), '~w/~w.f', [D, Class]),
    format(atom(NF), '~w/~w.n', [D, Class]),
    with_output_to(string(_), read_all(Spec, FF, NF)),
    statistics(cputime, C0),
    with_output_to(string(_),
                   aleph_induce([verbose=0, noise=10, element_join=EJ], Theory)),
    statistics(cputime, C1),
    Cpu is C1 - C0,
    aleph_run_summary(Summary),
    memberchk(clauses_constructed(Clauses), Summary).

%   The features the spec names, for every region set of the trial.
warm(TDir, Spec, Cpu) :-
    plocrl_experiment_prepare:spec_body_predicates(Spec, Preds),
    plocrl_experiment_prepare:spec_libraries(Spec, Libs),
    format(atom(P), '~w/*/*.[fn]', [TDir]),
    expand_file_name(P, Files),
    statistics(cputime, C0),
    forall(( member(F, Files), file_terms(F, class(_, Rs)) ),
           plocrl_experiment_prepare:scene_features(Preds, Libs, Rs)),
    statistics(cputime, C1),
    Cpu is C1 - C0.

file_terms(F, T) :-
    setup_call_cleanup(open(F, read, S),
                       ( repeat, read_term(S, T0, []),
                         ( T0 == end_of_file -> !, fail ; T = T0 ) ),
                       close(S)).
