:- module(plocrl_curved_native,
          [ curved_kind_native/2,           % +Region, -Kind
            curved_radius_bin_native/2,     % +Region, ?Bin
            curved_radius_bins_native/1,    % -Names
            curved_value_native/3,          % +Region, +Name, -Value
            curved_axis_angle_native/3,     % +Cylinder, +Plane, -Degrees
            curved_axis_angle_bin_native/3, % +Cylinder, +Plane, ?Bin
            curved_set_has_native/2,        % +Set, +Kind
            curved_flush_native/0,
            curved_statistics_native/2      % -Computed, -Cached
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_curved.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use library(plocrl/curved).
*/

%!  curved_kind_native(+Region, -Kind) is det.
%
%   Kind is `none`, `plane`, `cylinder` or `sphere`: the fitted surface
%   Region lies on (`none`: no fitted surface).

%!  curved_radius_bin_native(+Region, ?Bin) is semidet.
%!  curved_radius_bins_native(-Names) is det.
%
%   The radius bin of the cylinder or sphere Region lies on (fails for
%   another region); the radius bins, smallest first.

%!  curved_value_native(+Region, +Name, -Value) is semidet.
%
%   Name `radius`, `rms`, `coverage` (degrees), `length`, `axis_x`,
%   `axis_y`, `axis_z` (cylinder), `points` of Region's cylinder or
%   sphere, or `plane_rms` of any fitted surface; fails where the value
%   does not exist.
%
%   @error domain_error(curved_value, Name) for another name.

%!  curved_axis_angle_native(+Cylinder, +Plane, -Degrees) is semidet.
%!  curved_axis_angle_bin_native(+Cylinder, +Plane, ?Bin) is semidet.
%
%   The angle between a cylinder region's axis and a planar region's
%   normal, raw or in the paper's angle bins.

%!  curved_set_has_native(+Set, +Kind) is semidet.
%
%   Some region of the list Set lies on a surface of Kind.
%
%   @error domain_error(curved_kind, Kind) unless Kind is `cylinder` or
%   `sphere`.

%!  curved_flush_native is det.
%!  curved_statistics_native(-Computed, -Cached) is det.
%
%   Forgets every scene's curved summary; the summaries computed since
%   load and those held now.
