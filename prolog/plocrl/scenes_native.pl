:- module(plocrl_scenes_native,
          [ scene_register_native/3,    % +Id, +File, +Params
            scene_forget_native/1,      % +Id
            scene_spec_native/3,        % +Id, -File, -Params
            scene_registered_native/1,  % +Id
            scene_ids_native/1,         % -Ids
            scene_load_native/2,        % +Id, -RegionCount
            scene_input_default_native/3, % +Id, -Kind, -MinRegionBase
            scene_blob_native/2,        % +Id, -Blob
            scene_blob_id_native/2,     % +Blob, -Id
            scene_id_from_path_native/2, % +Path, -Id
            cache_set_size_native/1,    % +Scenes
            cache_flush_native/0,
            cache_reset_statistics_native/0,
            cache_set_dir_native/1,     % +Dir
            cache_dir_native/1,         % -Dir
            cache_clear_disk_native/1,  % -Removed
            cache_statistics_native/1,  % -Stats
            angle_bin_names_native/1,   % -Names
            ratio_bin_names_native/1    % -Names
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_scenes.cpp

The scene registry, the scene cache and the core's bin names, registered
in this module by plocrl4pl (library(plocrl/native)). Nothing here
validates its arguments beyond the types: use library(plocrl/scenes) and
library(plocrl/cache).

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

%!  cache_set_size_native(+Scenes) is det.
%!  cache_flush_native is det.
%!  cache_statistics_native(-Stats) is det.
%!  cache_reset_statistics_native is det.
%!  cache_set_dir_native(+Dir) is det.
%!  cache_dir_native(-Dir) is det.
%!  cache_clear_disk_native(-Removed) is det.
%
%   The caches, as documented in library(plocrl/cache).

%!  angle_bin_names_native(-Names) is det.
%!  ratio_bin_names_native(-Names) is det.
%
%   The core's bin names, in the paper's order.

%@ ?- use_module(library(plocrl/scenes_native)),
%@    angle_bin_names_native(Bs), length(Bs, N).
%@ Bs = ['0 ± 15', '-0 ± 15', '22.5 ± 15', '-22.5 ± 15', '45 ± 15'|...],
%@ N = 18.
