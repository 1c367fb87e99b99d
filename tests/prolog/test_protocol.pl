/*  Tests of the leave-classes-out protocol (plocrl_experiments(protocol)):
    the rotations are a deterministic halving of whatever classes there
    are, the choice rule prefers the earlier candidate within the margin,
    and a small protocol on real frames of the embedded data
    (tests/prolog/fixtures_tree) runs both candidates on the development
    classes, the chosen one and the baseline on the held-out classes, and
    writes its table.
*/
:- module(test_protocol, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(plocrl/experiments_path)).
:- use_module(plocrl_experiments(protocol)).
:- use_module(library(plocrl/results), [results_load/2]).

:- begin_tests(protocol_rules).

test(rotations_halve_the_classes) :-
    protocol_rotations([f, e, d, c, b, a], [rotations(3), seed(1000)], Rs),
    length(Rs, 3),
    forall(member(rotation(_, Dev, Held), Rs),
           ( length(Dev, 3), length(Held, 3),
             append(Dev, Held, All), msort(All, [a, b, c, d, e, f]) )),
    % the same seed gives the same rotations, another seed others
    protocol_rotations([a, b, c, d, e, f], [rotations(3), seed(1000)], Rs2),
    assertion(Rs2 == Rs),
    protocol_rotations([a, b, c, d, e, f], [rotations(3), seed(7)], Rs3),
    assertion(Rs3 \== Rs).

test(odd_count_rounds_the_development_half_up) :-
    protocol_rotations([a, b, c, d, e], [rotations(1)], [rotation(1, Dev, Held)]),
    assertion(length(Dev, 3)), assertion(length(Held, 2)).

test(too_few_classes, [error(domain_error(protocol_classes, [a, b, c]))]) :-
    protocol_rotations([c, b, a], [], _).

test(choose_the_best) :-
    protocol_choose([x-80.0, y-90.0, z-85.0], 1.0, C),
    assertion(C == y).

test(earlier_within_the_margin_wins) :-
    protocol_choose([x-89.5, y-90.0, z-85.0], 1.0, C),
    assertion(C == x),
    protocol_choose([x-88.9, y-90.0], 1.0, C2),
    assertion(C2 == y).

test(candidates_without_a_figure_are_skipped) :-
    protocol_choose([x-'-', y-70.0], 1.0, C),
    assertion(C == y),
    assertion(\+ protocol_choose([x-'-'], 1.0, _)).

test(pooled_choice_weighs_every_rotation) :-
    % y wins one rotation by 17 points and ties the others: a vote of
    % per-rotation winners (x, x, y with the margin) would take x
    Rows = [ row(1, _, _, [x-98.57, y-98.57], _, _, _, _, _),
             row(2, _, _, [x-77.96, y-94.83], _, _, _, _, _),
             row(3, _, _, [x-100.0, y-100.0], _, _, _, _, _) ],
    protocol_pooled(Rows, 1.0, Means, C),
    assertion(C == y),
    Means = [x-MX, y-MY],
    assertion(abs(MX - 92.1767) < 1.0e-3),
    assertion(abs(MY - 97.8) < 1.0e-3).

test(pooled_choice_prefers_the_earlier_within_the_margin) :-
    Rows = [ row(1, _, _, [x-90.0, y-91.0], _, _, _, _, _),
             row(2, _, _, [x-80.0, y-80.5], _, _, _, _, _) ],
    protocol_pooled(Rows, 1.0, _, C),
    assertion(C == x).

test(pooled_choice_needs_a_figure_in_every_rotation) :-
    % y's one figure is higher, but a mean over one easy rotation does
    % not compete with x's mean over both
    Rows = [ row(1, _, _, [x-90.0, y-99.0], _, _, _, _, _),
             row(2, _, _, [x-80.0, y-'-'], _, _, _, _, _) ],
    protocol_pooled(Rows, 1.0, Means, C),
    assertion(Means == [x-85.0, y-'-']),
    assertion(C == x),
    assertion(\+ protocol_pooled([row(1, _, _, [x-'-'], _, _, _, _, _)], 1.0, _, _)).

:- end_tests(protocol_rules).

:- begin_tests(protocol_run).

test(small_protocol_on_real_frames,
     [setup(( tmp_file(plocrl_protocol, D), make_directory(D) )),
      cleanup(delete_directory_and_contents(D))]) :-
    module_property(test_protocol, file(Here)),
    file_directory_name(Here, TD),
    directory_file_path(TD, 'fixtures_tree/protocol.pl', Fixture),
    read_file_to_terms(Fixture, [protocol(small, Os0)], []),
    directory_file_path(D, out, Out),
    select(out(_), Os0, Os1),
    directory_file_path(D, 'protocol.pl', Defs),
    setup_call_cleanup(open(Defs, write, S),
                       portray_clause(S, protocol(small, [out(Out)|Os1])),
                       close(S)),
    directory_file_path(D, tables, Tables),
    with_output_to(string(Log),
                   protocol_run(Defs, [table_dir(Tables), quiet(true), threads(2)])),
    % the classes of the first candidate, halved by seed 1001
    protocol_rotations([ball, cereal_box, spray, water_bottle], [rotations(1), seed(1000)],
                       [rotation(1, Dev, Held)]),
    protocol_rows(Defs, small, [row(1, Dev1, Held1, Scores, Chosen, CD, CH, BD, BH)]),
    assertion(Dev1 == Dev), assertion(Held1 == Held),
    Scores = [tree5-A5, tree6-A6],
    assertion(( number(A5), number(A6) )),
    assertion(memberchk(Chosen, [tree5, tree6])),
    assertion(memberchk(Chosen-CD, Scores)),
    maplist([X]>>assertion(( number(X), X >= 0, X =< 100 )), [CH, BD, BH]),
    % the held-out run has a result for each held-out class and trial, and
    % no other candidate ran there
    format(atom(HD), '~w/rotation_1/held/~w', [Out, Chosen]),
    results_load(HD, HRs),
    findall(C, member(result(_, C, _), HRs), Cs0), sort(Cs0, Cs),
    assertion(Cs == Held),
    ( Chosen == tree5 -> Other = tree6 ; Other = tree5 ),
    format(atom(OD), '~w/rotation_1/held/~w', [Out, Other]),
    assertion(\+ exists_directory(OD)),
    directory_file_path(Tables, 'protocol.md', MD),
    read_file_to_string(MD, Text, []),
    once(sub_string(Text, _, _, _, "| 1 |")),
    once(sub_string(Text, _, _, _, "Mean development accuracy over all rotations (1)")),
    once(sub_string(Log, _, _, _, "mean development scores")),
    once(sub_string(Log, _, _, _, "chosen")),
    assertion(\+ sub_string(Log, _, _, _, "FAILED")).

:- end_tests(protocol_run).
