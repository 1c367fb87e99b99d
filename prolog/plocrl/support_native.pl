:- module(plocrl_support_native,
          [ support_role_native/2,          % +Region, ?Role
            support_roles_native/2,         % +Id, -Roles
            support_value_native/3,         % +Region, +Name, -Value
            support_scene_native/2,         % +Id, -Info
            support_cache_flush_native/0,
            support_cache_statistics_native/2 % -Computed, -Held
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_support.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use library(plocrl/support).
*/

%!  support_role_native(+Region, ?Role) is semidet.
%!  support_roles_native(+Id, -Roles) is det.
%
%   Role is `object`, `support` or `background`; Roles the roles of the
%   regions 1..n of scene Id, in order. Errors as region_ref/3.

%!  support_value_native(+Region, +Name, -Value) is semidet.
%
%   Name `mass_height` or `base_height` (metres above the support plane)
%   or `angle` (degrees between the region's visible normal and the
%   support's up); fails for a scene without support.
%
%   @error domain_error(support_value, Name) for another name.

%!  support_scene_native(+Id, -Info) is det.
%
%   Info is support_scene(Seed, up(X, Y, Z), Offset, Core, depth(Near,
%   Far)): Seed and Core region numbers (0 = none), Near and Far the
%   object's depth interval in metres (0 when there is none).

%!  support_cache_flush_native is det.
%!  support_cache_statistics_native(-Computed, -Held) is det.
%
%   Forgets every scene's support table; the tables computed since load
%   and those held now.
