:- module(plocrl_adjacency_native,
          [ adjacency_contacts_native/3,    % +Region1, +Region2, -Count
            adjacency_edge_native/3,        % +Region1, +Region2, ?Kind
            adjacency_neighbours_native/2,  % +Region, -Regions
            adjacency_shape_native/3,       % +Region1, +Region2, -Shape
            adjacency_flush_native/0,
            adjacency_statistics_native/2   % -Computed, -Held
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_adjacency.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use
library(plocrl/adjacency).
*/

%!  adjacency_contacts_native(+Region1, +Region2, -Count) is semidet.
%!  adjacency_edge_native(+Region1, +Region2, ?Kind) is semidet.
%!  adjacency_neighbours_native(+Region, -Regions) is det.
%
%   The contacts of the pair (boundary pixels touching the other region,
%   both ways; 0 for none); the pair is adjacent and its edge is Kind
%   (`convex`, `concave` or `neither`); the regions adjacent to Region.
%   The pair versions fail for regions of two scenes and a region with
%   itself.

%!  adjacency_shape_native(+Region1, +Region2, -Shape) is semidet.
%
%   Shape is shape(Elevation12, Elevation21, Angle), the raw values of
%   the edge test in degrees; fails for regions that do not touch.

%!  adjacency_flush_native is det.
%!  adjacency_statistics_native(-Computed, -Held) is det.
%
%   Forgets every scene's contact table; the tables computed since load
%   and those held now.
