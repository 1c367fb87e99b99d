% A small protocol for tests/prolog/test_protocol.pl: two tree candidates
% of fixtures_tree/experiments.pl, one rotation. out(...) is set by the
% test (the definitions are rewritten into its folder).
protocol(small, [ definitions('tests/prolog/fixtures_tree/experiments.pl'),
                  candidates([ 'tree5' - tree5, 'tree6' - tree6 ]),
                  rotations(1), seed(1000), margin(1.0),
                  out('OUT') ]).
