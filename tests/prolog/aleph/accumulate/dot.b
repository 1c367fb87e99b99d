% Knowledge accumulation, first concept: a part is a dot when it is red
% and round (three literals).
:- set(clauselength, 3).

:- modeh(1, dot(+part)).
:- modeb(1, colour(+part, #colour)).
:- modeb(1, shape(+part, #shape)).
:- determination(dot/1, colour/2).
:- determination(dot/1, shape/2).

:- consult(parts).
