:- module(plocrl,
          [ % scenes
            scene_open/3,               % +File, -Scene, +Options
            scene_register/3,           % +Id, +File, +Options
            scene_unregister/1,         % +Id
            load_scene_manifest/1,      % +File
            scene_registered/3,         % ?Id, ?File, ?Options
            scene_id/2,                 % +Scene, -Id
            segment/2,                  % +Scene, -Regions
            scene_region_count/2,       % +Scene, -Count
            scene_input_default/3,      % +Scene, -Kind, -MinRegionBase
            scene_input_defaults/2,     % +IdOptions, -Counts
            region/1,                   % ?Region
            % features
            normal_spherical_theta/2,   % +Region, ?AngleBin
            normal_spherical_phi/2,     % +Region, ?AngleBin
            ch_ratio/2,                 % +Region, ?RatioBin
            ratio_xy/2,                 % +Region, ?RatioBin
            ratio_yz/2,                 % +Region, ?RatioBin
            ratio_xz/2,                 % +Region, ?RatioBin
            distributed_along/2,        % +Region, ?Axis
            obb_ratio12/2,              % +Region, ?RatioBin
            obb_ratio13/2,              % +Region, ?RatioBin
            obb_ratio23/2,              % +Region, ?RatioBin
            angle/3,                    % +Region1, +Region2, ?AngleBin
            dr_xy/3,                    % +Region1, +Region2, ?Direction
            dr_xz/3,                    % +Region1, +Region2, ?Direction
            rel_dif_nv_alpha/3,         % +Region1, +Region2, ?AngleBin
            rel_dif_nv_phi/3,           % +Region1, +Region2, ?AngleBin
            rel_dif_nv_theta/3,         % +Region1, +Region2, ?AngleBin
            n_of_parts/2,               % +RegionSet, ?N
            rs_obb_ratio12/2,           % +RegionSet, ?RatioBin
            rs_obb_ratio13/2,           % +RegionSet, ?RatioBin
            rs_obb_ratio23/2,           % +RegionSet, ?RatioBin
            region_feature/3,           % +Region, +Name, -Value
            pair_feature/4,             % +Region1, +Region2, +Name, -Value
            set_feature/3,              % +RegionSet, +Name, -Value
            anglebin/1,                 % ?Bin
            ratiobin/1,                 % ?Bin
            angle_bin/1,                % ?Bin
            ratio_bin/1,                % ?Bin
            axis/1,                     % ?Axis
            direction/1,                % ?Direction
            region_set/1,               % ?RegionSet
            % export
            export_features/2,          % +ScenesOrRegions, +File
            export_features/3,          % +ScenesOrRegions, +File, +Options
            % caches
            plocrl_set_cache_size/1,    % +Scenes
            plocrl_flush_cache/0,
            plocrl_cache_statistics/1,  % -Stats
            plocrl_cache_statistic/2,   % ?Name, -Value
            plocrl_reset_cache_statistics/0,
            plocrl_set_cache_dir/1,     % +Dir
            plocrl_cache_dir/1,         % -Dir
            plocrl_disable_disk_cache/0,
            plocrl_clear_disk_cache/0,
            plocrl_clear_disk_cache/1   % -Removed
          ]).
:- use_module(plocrl/scenes).
:- use_module(plocrl/features).
:- use_module(plocrl/feature_lines).     % the element join's lines, one call each
:- use_module(plocrl/export).
:- use_module(plocrl/cache).
:- use_module(plocrl/theory_description, []).  % what a written theory records (the engine's hook)

/** <module> plocrl: plane-based object categorisation in Prolog

The entry module: everything a learning session needs from plocrl.
Depth frames become scenes (library(plocrl/scenes)), their planar
regions `r(SceneId, N)` get the paper's features as lazily computed
predicates (library(plocrl/features)), which can also be written out as
a features.b file (library(plocrl/export)); the caches behind them are
in library(plocrl/cache).

Load it with `use_module(library(plocrl))` with the foreign library on
the `foreign` search path, as `./plocrl shell` does.
*/

%@ ?- scene_open('data/uw-scenes/table_1/table_1_60_depth.png', S,
%@               [camera(kinect)]), segment(S, Rs), member(R, Rs), obb_ratio12(R, B).
%@ S = <plocrl_scene>(table_1_60),
%@ Rs = [r(table_1_60, 1), r(table_1_60, 2), r(table_1_60, 3)|...],
%@ R = r(table_1_60, 1),
%@ B = '2.0 ± 0.25' ;
%@ S = <plocrl_scene>(table_1_60),
%@ Rs = [r(table_1_60, 1), r(table_1_60, 2), r(table_1_60, 3)|...],
%@ R = r(table_1_60, 2),
%@ B = '6.0 ± 0.25' .
