% Two classes separated by size (a: 1-5, b: 11-16) and one b object of
% size 3, the only green one: an unpruned tree isolates it by its colour,
% C4.5's pessimistic pruning (confidence 0.25) folds that split back.
:- set(minpos, 1).

:- modeh(1, class(#cls, +obj)).
:- modeb(1, colour(+obj, #colour)).
:- modeb(1, size(+obj, -num)).
:- modeb(1, lteq(+num, #num)).
:- lazy_evaluate(lteq/2).
:- determination(class/2, colour/2).
:- determination(class/2, size/2).
:- determination(class/2, lteq/2).

cls(C) :- atom(C).
lteq(X, Y) :- number(X), number(Y), X =< Y.

size(a1, 1). size(a2, 2). size(a3, 3). size(a4, 4). size(a5, 5). size(a6, 5).
size(b1, 11). size(b2, 12). size(b3, 13). size(b4, 14). size(b5, 15). size(b6, 16).
size(b7, 3).
colour(b7, green).
colour(O, blue) :- member(O, [a1, a2, a3, a4, a5, a6, b1, b2, b3, b4, b5, b6]).
