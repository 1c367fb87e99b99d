% plocrl spec, report Figure 7.3: stairs rules "using only angle
% predicates": member/2, n_of_parts/2 and angle/3 (the report's three
% non-recursive rules use nothing else), with Figure 6.1's recall numbers.
% Examples are class(Class, RegionSet), as for specs/stairs.b.
:- use_module(library(plocrl)).
:- use_module(library(lists), [member/2]).

% Settings of report section 6.
:- set(clauselength, 10).
:- set(nodes, 10000).
:- set(minpos, 1).

:- modeh(1, class(#class_name, +region_set)).
:- modeb(*, member(-region, +region_set)).
:- modeb(*, n_of_parts(+region_set, #n)).
:- modeb(1, angle(+region, +region, #angle_bin)).

:- commutative(angle/3).

:- determination(class/2, member/2).
:- determination(class/2, n_of_parts/2).
:- determination(class/2, angle/3).

class_name(C) :- atom(C).
n(N) :- integer(N), N >= 0.
