:- module(test_results, [test_results/0]).
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(plocrl/results)).

/** <module> Tests of library(plocrl/results): atomic writes and resuming
*/

test_results :-
    run_tests([plocrl_results]).

fresh_dir(D) :-
    tmp_file(plocrl_results, D),
    make_directory(D).

remove_dir(D) :-
    catch(delete_directory_and_contents(D), _, true).

this_dir(Dir) :-
    source_file(test_results:test_results, F),
    file_directory_name(F, Dir).

:- begin_tests(plocrl_results, [setup(true)]).

test(save_and_load, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    result_save(D, result(2, ball, [tp(4), theory([(class(ball, X) :- member(_, X))])])),
    result_save(D, result(1, cereal_box, [tp(7)])),
    result_save(D, result(1, ball, [tp(5), fp(1)])),
    results_load(D, Rs),
    assertion(Rs = [ result(1, ball, [tp(5), fp(1)]),
                     result(1, cereal_box, [tp(7)]),
                     result(2, ball, [tp(4), theory([(class(ball, A) :- member(_, A))])])
                   ]),
    % the clause keeps its shared variable through the file
    Rs = [_, _, result(2, ball, [_, theory([(class(ball, V) :- member(_, W))])])],
    assertion(V == W).

test(done, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    \+ result_done(D, 1, ball),
    result_save(D, result(1, ball, [tp(1)])),
    assertion(result_done(D, 1, ball)),
    assertion(\+ result_done(D, 1, coffee_mug)),
    assertion(\+ result_done(D, 2, ball)).

test(replace, [setup(fresh_dir(D)), cleanup(remove_dir(D)), R == result(1, ball, [tp(9)])]) :-
    result_save(D, result(1, ball, [tp(1)])),
    result_save(D, result(1, ball, [tp(9)])),
    result_load(D, 1, ball, R).

test(missing_dir_is_empty, [Rs == []]) :-
    results_load('/nonexistent/plocrl/results', Rs).

test(bad_result, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                  error(type_error(result, result(0, ball, [])))]) :-
    result_save(D, result(0, ball, [])).

test(bad_counts, [setup(fresh_dir(D)), cleanup(remove_dir(D)),
                  error(type_error(result, result(1, ball, [tp(-1)])))]) :-
    result_save(D, result(1, ball, [tp(-1)])).

% A result file cut short, empty, or with a count that is no count is left
% out with a warning and is not done: the resumed run redoes its job.
test(bad_files_left_out_and_redone, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    result_save(D, result(1, ball, [tp(5), fp(1)])),
    result_save(D, result(1, cereal_box, [tp(7)])),
    result_save(D, result(1, coffee_mug, [tp(2)])),
    result_file(D, 1, cereal_box, CF), result_file(D, 1, coffee_mug, MF),
    setup_call_cleanup(open(CF, write, S1), format(S1, "result(1, cereal_box, [tp(7", []), close(S1)),
    setup_call_cleanup(open(MF, write, S2), format(S2, "result(1, coffee_mug, [tp(x)]).~n", []), close(S2)),
    with_output_to(string(_), results_load(D, Rs)),
    assertion(Rs == [result(1, ball, [tp(5), fp(1)])]),
    assertion(result_done(D, 1, ball)),
    assertion(\+ result_done(D, 1, cereal_box)),
    assertion(\+ result_done(D, 1, coffee_mug)).

% Eight threads save the ten classes of one trial at once.
test(concurrent_saves, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    numlist(1, 10, Ns),
    concurrent_forall(member(N, Ns),
                      ( format(atom(C), 'class_~w', [N]),
                        result_save(D, result(3, C, [tp(N)])) ),
                      [threads(8)]),
    results_load(D, Rs),
    length(Rs, Len),
    assertion(Len == 10),
    assertion(forall(member(N, Ns), ( format(atom(C), 'class_~w', [N]),
                                      memberchk(result(3, C, [tp(N)]), Rs) ))).

% A writer that raises half-way leaves neither the file nor a temporary.
test(failed_write_leaves_nothing, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    directory_file_path(D, 'out.txt', F),
    catch(write_file_atomically(F, half_then_raise), boom, true),
    assertion(\+ exists_file(F)),
    directory_files(D, Names),
    msort(Names, Sorted),
    assertion(Sorted == ['.', '..']).

test(failed_write_keeps_old, [setup(fresh_dir(D)), cleanup(remove_dir(D)), Text == "old\n"]) :-
    directory_file_path(D, 'out.txt', F),
    write_file_atomically(F, [S]>>format(S, "old~n", [])),
    \+ write_file_atomically(F, [S]>>(format(S, "new~n", []), fail)),
    read_file_to_string(F, Text, []).

test(missing_folder, [error(existence_error(directory, '/nonexistent/plocrl'))]) :-
    write_file_atomically('/nonexistent/plocrl/x.txt', [S]>>write(S, x)).

% A separate swipl process saves two results, then dies (halt, no cleanup)
% in the middle of writing the third. The two finished results survive, the
% third is not "done", and its leftover temporary file is ignored.
test(killed_run_loses_nothing, [setup(fresh_dir(D)), cleanup(remove_dir(D))]) :-
    this_dir(TestDir),
    directory_file_path(TestDir, '../../prolog', Lib),
    format(atom(Goal),
           "use_module(library(plocrl/results)), \c
            result_save(~q, result(1, ball, [tp(3)])), \c
            result_save(~q, result(1, spray, [tp(4)])), \c
            result_file(~q, 2, ball, F), file_directory_name(F, TD), make_directory_path(TD), \c
            write_file_atomically(F, [S]>>(write(S, 'result(2, ball, [tp('), flush_output(S), halt(3)))",
           [D, D, D]),
    format(atom(Lib1), 'library=~w', [Lib]),
    process_create(path(swipl), ['-q', '-p', Lib1, '-g', Goal, '-t', 'halt(0)'],
                   [process(Pid), stdout(null), stderr(null)]),
    process_wait(Pid, Status),
    assertion(Status == exit(3)),
    results_load(D, Rs),
    assertion(Rs == [result(1, ball, [tp(3)]), result(1, spray, [tp(4)])]),
    assertion(\+ result_done(D, 2, ball)),
    % the interrupted pair is redone on resume; then everything is there
    result_save(D, result(2, ball, [tp(5)])),
    results_load(D, Rs2),
    assertion(Rs2 == [result(1, ball, [tp(3)]), result(1, spray, [tp(4)]),
                      result(2, ball, [tp(5)])]).

:- end_tests(plocrl_results).

half_then_raise(S) :-
    write(S, 'half'),
    throw(boom).
