:- module(plocrl_features_native,
          [ remembered_scene_hits_native/1, % -Hits
            remembered_scene_hits_reset_native/0,
            region_feature_bin_native/3, % +Feature, +Region, ?Bin
            pair_feature_bin_native/4,  % +Feature, +Region1, +Region2, ?Bin
            region_line_native/4,       % +Feature, +List, +Bin, -Bits
            pair_line_native/6,         % +Feature, +Fixed, +Side, +List, +Bin, -Bits
            region_value_native/4,      % +Id, +N, +Feature, -Value
            pair_bin_native/5,          % +Id, +N1, +N2, +Feature, -Bin
            pair_value_native/5,        % +Id, +N1, +N2, +Feature, -Value
            set_bin_native/3,           % +Set, +Feature, -Bin
            region_set_warm_native/3,   % +Set, +Regions, +Pairs
            set_value_native/3,         % +Set, +Feature, -Value
            feature_table_native/1      % -NameTables
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_features.cpp

The paper's features of regions, pairs and region sets, raw or binned,
registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use
library(plocrl/features) and library(plocrl/feature_lines).
*/

%!  region_feature_bin_native(+Feature, +Region, ?Bin) is semidet.
%!  pair_feature_bin_native(+Feature, +Region1, +Region2, ?Bin) is semidet.
%
%   The binned feature predicates of library(plocrl/features) in one call
%   each, with their whole error contract (region_ref/3's checks, the
%   existence errors, type_error / domain_error for a bound Bin that is not
%   a bin of the feature's type, checked only when it is not the answer).
%   The pair version fails for regions of two scenes, a region with itself
%   and a dropped directional relation.

%!  region_line_native(+Feature, +List, +Bin, -Bits) is det.
%!  pair_line_native(+Feature, +Fixed, +Side, +List, +Bin, -Bits) is det.
%
%   The same over every element E of List at once: bit I of Bits is set
%   when region_feature_bin_native(Feature, E, Bin), resp.
%   pair_feature_bin_native(Feature, Fixed, E, Bin) (Side 1) or
%   pair_feature_bin_native(Feature, E, Fixed, Bin) (Side 2), holds for
%   the I-th element E; an element on which that call would raise raises
%   the same error, the first in list order. Bin must be bound. Bits is
%   an integer for a list of at most 60 elements, else the list of its
%   60-bit chunks, lowest first (library(plocrl/feature_lines) joins
%   them).

%   Each thread remembers the scene of its last query (weakly: a scene
%   the cache drops is asked for again), so that a run of queries on one
%   scene skips the cache's lookup.

%!  remembered_scene_hits_native(-Hits) is det.
%!  remembered_scene_hits_reset_native is det.
%
%   The scene lookups served by the remembered scene: memory hits that
%   cache_statistics_native/1 does not count (library(plocrl/cache) adds
%   them to its `hits`).

%!  region_value_native(+Id, +N, +Feature, -Value) is det.
%!  pair_bin_native(+Id, +N1, +N2, +Feature, -Bin) is semidet.
%!  pair_value_native(+Id, +N1, +N2, +Feature, -Value) is semidet.
%!  set_bin_native(+Set, +Feature, -Bin) is semidet.
%!  set_value_native(+Set, +Feature, -Value) is semidet.
%
%   A feature of region N, of the pair (N1, N2) of scene Id, or of the
%   region list Set, binned or raw. The pair versions fail for N1 == N2
%   and for a dropped directional relation, the set versions for regions
%   of several scenes; the set versions check the list's elements as
%   region_ref/3 does (in C: ALEPH calls them on whole example lists).
%
%   @error existence_error(region, r(Id, N)) for a number out of range.
%   @error domain_error(region_feature, Feature) (pair_feature,
%   set_feature) for an unknown name; domain_error(binned_pair_feature,
%   Feature) (binned_set_feature) for a feature without a bin asked for
%   its bin (also by pair_feature_bin_native/4 and pair_line_native/6).

%!  region_set_warm_native(+Set, +Regions, +Pairs) is semidet.
%
%   Computes now, and keeps as a later query would, the features of the
%   regions of Set (Regions `true`) and of each pair of them (Pairs
%   `true`); fails for regions of different scenes.

%!  feature_table_native(-NameTables) is det.
%
%   Name-Table for every binned feature a scene's tables answer, in the
%   order of the foreign library's feature table
%   (cpp/foreign/feature_table.hpp): Table `region`, `pair` or
%   `directional`.

