:- module(plocrl_feature_lines, []).
:- use_module(features_native, [region_line_native/4, pair_line_native/6]).
:- use_module(features, [table_feature/2]).

/** <module> Feature lines: the binned feature tests over a whole list at once

The ILP engine's element join (aleph/aleph_join.pl) makes, per example,
the truth of a test on every element of a region set: a line of bits.
It asks the hook aleph:join_test_line/3 once per test of a plan for a
faster way than calling the test on each element in turn; this module
answers it for the binned region and pair predicates of
library(plocrl/features) with a bin constant, so that a line is one
foreign call instead of one call (and its Prolog around it) per element.
The bits, and the first error in list order, are those the calls in
turn give.
*/

:- multifile aleph:join_test_line/3.

%   aleph:join_test_line(+Test, +Var, -Line): call(Line, List, Bits) gives
%   the line of Test (qualified by the module that defines its predicate)
%   with Var on each element of List.
aleph:join_test_line(plocrl_features:G, V, Line) :-
    compound(G),
    compound_name_arity(G, F, A),
    line(A, F, G, V, Line).

line(2, F, G, V, plocrl_feature_lines:region_line(F, Bin)) :-
    region_line_feature(F),
    arg(1, G, R), arg(2, G, Bin),
    R == V, atom(Bin).
line(3, F, G, V, plocrl_feature_lines:pair_line(F, Fixed, Side, Bin)) :-
    pair_line_feature(F),
    arg(1, G, R1), arg(2, G, R2), arg(3, G, Bin),
    atom(Bin), var(R1), var(R2), R1 \== R2,
    (   R2 == V -> Fixed = R1, Side = 1
    ;   R1 == V -> Fixed = R2, Side = 2
    ).

% The predicates of library(plocrl/features) that are one
% region_feature_bin_native/3, resp. pair_feature_bin_native/4, call:
% those answered from a scene's tables.
region_line_feature(F) :-
    table_feature(F, region).

pair_line_feature(F) :-
    (   table_feature(F, pair) ; table_feature(F, directional) ), !.

%!  region_line(+Feature, +Bin, +List, -Bits) is det.
%!  pair_line(+Feature, +Fixed, +Side, +Bin, +List, -Bits) is det.
%
%   Bits: bit I set when Feature's predicate holds with the I-th element
%   of List (pair_line: as the second region when Side is 1, the first
%   when it is 2, Fixed the other).
region_line(F, Bin, L, Bits) :-
    region_line_native(F, L, Bin, B),
    line_integer(B, Bits).

pair_line(F, Fixed, Side, Bin, L, Bits) :-
    pair_line_native(F, Fixed, Side, L, Bin, B),
    line_integer(B, Bits).

%   The native lines give more than 60 bits as their 60-bit chunks,
%   lowest first.
line_integer(B, Bits) :-
    (   integer(B)
    ->  Bits = B
    ;   chunks_integer(B, 0, Bits)
    ).

chunks_integer([], _, 0).
chunks_integer([C|Cs], Shift, Bits) :-
    Shift1 is Shift + 60,
    chunks_integer(Cs, Shift1, Bits0),
    Bits is Bits0 \/ (C << Shift).
