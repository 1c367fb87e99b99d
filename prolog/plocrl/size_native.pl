:- module(plocrl_size_native,
          [ size_region_native/3,       % +Which, +Region, ?Value
            size_region_bin_native/3,   % +Which, +Region, ?Bin
            size_set_native/3,          % +Which, +Set, ?Value
            size_set_bin_native/3,      % +Which, +Set, ?Bin
            size_bin_names_native/2,    % -LengthBins, -AreaBins
            size_statistics_native/2    % -RegionsComputed, -SetsComputed
          ]).
:- use_module(native, []).   % loads plocrl4pl

/** <module> The foreign predicates of cpp/foreign/pl_size.cpp

Registered in this module by plocrl4pl (library(plocrl/native)). Nothing
here validates its arguments beyond the types: use library(plocrl/size).
*/

%!  size_region_native(+Which, +Region, ?Value) is semidet.
%!  size_region_bin_native(+Which, +Region, ?Bin) is semidet.
%!  size_set_native(+Which, +Set, ?Value) is semidet.
%!  size_set_bin_native(+Which, +Set, ?Bin) is semidet.
%
%   Which is `d1`, `d2`, `d3` (metres) or `area` (m²), for a set also
%   `count` (raw only): the rounded value or its bin. The set versions
%   fail for a set that mixes scenes.
%
%   @error domain_error(region_size, Which), domain_error(set_size,
%   Which) for another Which; domain_error(non_empty_list, []).

%!  size_bin_names_native(-LengthBins, -AreaBins) is det.
%!  size_statistics_native(-RegionsComputed, -SetsComputed) is det.
%
%   The bins, smallest first; the sizes computed since load.
