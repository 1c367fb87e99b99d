% Lever 5's test problem: red/1 covers every positive and one negative of
% the training set, so it is acceptable at noise 1 but not at noise 0; the
% test sets (fold1_test, fold2_test) follow red/1.
:- modeh(1, good(+item)).
:- modeb(1, red(+item)).
:- modeb(1, small(+item)).
:- determination(good/1, red/1).
:- determination(good/1, small/1).
:- set(clauselength, 2).

red(p1). red(p2). red(p3). red(p4). red(p5). red(p6). red(n1).
red(q1). red(q2). red(q3).
small(p1). small(p2). small(n2).
