% A hand-made multi-class problem with a known tree: an object is a
% `ring` when one of its parts is red; otherwise a `cube` when its size
% is at most 5, else a `tower`. Sizes of the classes: cubes 2-4, towers
% 8-12, so the margin threshold is 6 (the midpoint of 4 and 8).
:- set(minpos, 2).
:- set(mingain, 0.05).

:- modeh(1, class(#cls, +obj)).
:- modeb(*, part(+obj, -part)).
:- modeb(1, colour(+part, #colour)).
:- modeb(1, size(+obj, -num)).
:- modeb(1, lteq(+num, #num)).
:- lazy_evaluate(lteq/2).
:- determination(class/2, part/2).
:- determination(class/2, colour/2).
:- determination(class/2, size/2).
:- determination(class/2, lteq/2).

cls(C) :- atom(C).
lteq(X, Y) :- number(X), number(Y), X =< Y.

part(r1, r1a). part(r1, r1b). colour(r1a, red). colour(r1b, blue). size(r1, 3).
part(r2, r2a). colour(r2a, red). size(r2, 10).
part(r3, r3a). part(r3, r3b). colour(r3a, green). colour(r3b, red). size(r3, 7).
part(r4, r4a). colour(r4a, red). size(r4, 2).
part(c1, c1a). colour(c1a, blue). size(c1, 2).
part(c2, c2a). part(c2, c2b). colour(c2a, green). colour(c2b, blue). size(c2, 3).
part(c3, c3a). colour(c3a, green). size(c3, 4).
part(c4, c4a). colour(c4a, blue). size(c4, 4).
part(t1, t1a). colour(t1a, blue). size(t1, 8).
part(t2, t2a). part(t2, t2b). colour(t2a, green). colour(t2b, green). size(t2, 12).
part(t3, t3a). colour(t3a, blue). size(t3, 9).
part(t4, t4a). colour(t4a, green). size(t4, 11).
