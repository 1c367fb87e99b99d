:- module(plocrl_native,
          [ scene_register_native/3,    % +Id, +File, +Params
            scene_forget_native/1,      % +Id
            scene_spec_native/3,        % +Id, -File, -Params
            scene_registered_native/1,  % +Id
            scene_ids_native/1,         % -Ids
            scene_load_native/2,        % +Id, -RegionCount
            scene_blob_native/2,        % +Id, -Blob
            scene_blob_id_native/2,     % +Blob, -Id
            scene_id_from_path_native/2, % +Path, -Id
            scene_input_default_native/3, % +Id, -Kind, -MinRegionBase
            region_feature_bin_native/3, % +Feature, +Region, ?Bin
            pair_feature_bin_native/4,  % +Feature, +Region1, +Region2, ?Bin
            region_line_native/4,       % +Feature, +List, +Bin, -Bits
            pair_line_native/6,         % +Feature, +Fixed, +Side, +List, +Bin, -Bits
            remembered_scene_hits_native/1, % -Hits
            remembered_scene_hits_reset_native/0,
            region_value_native/4,      % +Id, +N, +Feature, -Value
            pair_bin_native/5,          % +Id, +N1, +N2, +Feature, -Bin
            pair_value_native/5,        % +Id, +N1, +N2, +Feature, -Value
            set_bin_native/3,           % +Set, +Feature, -Bin
            set_value_native/3,         % +Set, +Feature, -Value
            region_set_warm_native/3,   % +Set, +Regions, +Pairs
            cache_set_size_native/1,    % +Scenes
            cache_flush_native/0,
            cache_statistics_native/1,  % -Stats
            cache_reset_statistics_native/0,
            cache_set_dir_native/1,     % +Dir
            cache_dir_native/1,         % -Dir
            cache_clear_disk_native/1,  % -Removed
            angle_bin_names_native/1,   % -Names
            feature_table_native/1,     % -NameTables
            ratio_bin_names_native/1    % -Names
          ]).
:- use_foreign_library(foreign(plocrl4pl)).

/** <module> The plocrl foreign library, as loaded

The predicates of cpp/foreign (plocrl4pl.so), gathered in one module so
that the library is loaded once and the documented modules (scenes,
features, export, cache) import exactly what they call. Nothing here
validates its arguments beyond the types: use library(plocrl).

Scene handles are blobs of type `plocrl_scene`, printed as
`<plocrl_scene>(Id)`; regions are `r(Id, N)`.
*/

%!  scene_register_native(+Id, +File, +Params) is det.
%!  scene_forget_native(+Id) is det.
%!  scene_spec_native(+Id, -File, -Params) is det.
%!  scene_registered_native(+Id) is semidet.
%!  scene_ids_native(-Ids) is det.
%
%   The registry. Params is `scene_params(Camera, XStep, YStep, Loc, Mask,
%   MaxRange, Angle, DistanceThreshold, MinRegionBase, Smoothing, Preset,
%   NormalRadius, DistanceFactor)`, each argument `default` or a value
%   checked by library(plocrl/scenes).
%
%   @error existence_error(scene, Id) for an unregistered Id.

%!  scene_load_native(+Id, -RegionCount) is det.
%
%   Loads scene Id (memory, disk cache or segmentation) and gives its
%   number of regions.
%
%   @error existence_error(file, File), domain_error(scene_file, File),
%   permission_error(open, source_sink, File) from the core.

%!  scene_blob_native(+Id, -Blob) is det.
%!  scene_blob_id_native(+Blob, -Id) is det.
%!  scene_id_from_path_native(+Path, -Id) is det.
%
%   Scene handles (blobs of type `plocrl_scene`) and the id the core
%   derives from a file name.

%!  scene_input_default_native(+Id, -Kind, -MinRegionBase) is det.
%
%   Kind is what registered scene Id is, `crop` (placed by a crop
%   location: loc, or the `_loc.txt` of an `X_depthcrop` image),
%   `full_frame` or `point_cloud`, and MinRegionBase (a float) the base
%   its segmentation uses: the scene's min_region_base option, else the
%   kind's default (cpp/core/input_defaults.hpp).
%
%   @error existence_error(scene, Id) for an unregistered Id.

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
%   set_feature) for an unknown name.

%!  cache_set_size_native(+Scenes) is det.
%!  cache_flush_native is det.
%!  cache_statistics_native(-Stats) is det.
%!  cache_reset_statistics_native is det.
%!  cache_set_dir_native(+Dir) is det.
%!  cache_dir_native(-Dir) is det.
%!  cache_clear_disk_native(-Removed) is det.
%
%   The caches, as documented in library(plocrl/cache).

%!  feature_table_native(-NameTables) is det.
%
%   Name-Table for every binned feature a scene's tables answer, in the
%   order of the foreign library's feature table
%   (cpp/foreign/feature_table.hpp): Table `region`, `pair` or
%   `directional`.

%!  angle_bin_names_native(-Names) is det.
%!  ratio_bin_names_native(-Names) is det.
%
%   The core's bin names, in the paper's order.

%@ ?- plocrl_native:angle_bin_names_native(Bs), length(Bs, N).
%@ Bs = ['0 ± 15', '-0 ± 15', '22.5 ± 15', '-22.5 ± 15', '45 ± 15'|...],
%@ N = 18.
