:- module(plocrl_grid_native,
          [ scene_grid_native/6         % +Id, +DepthFile, -Width, -Height, -Scale, -Runs
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicate of cpp/foreign/pl_grid.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use library(plocrl/render).
*/

%!  scene_grid_native(+Id, +DepthFile, -Width, -Height, -Scale, -Runs) is det.
%
%   Width x Height is the grid of scene Id's organized cloud, Scale the
%   label picture's enlargement, Runs the grid row-major as Label-Count
%   pairs (Label the region number, 0 for a valid point in no region, -1
%   for no reading); DepthFile gets the depth picture, written atomically.
