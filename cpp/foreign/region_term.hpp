#pragma once
// Region terms r(SceneId, N) taken apart with the errors every feature
// predicate raises, shared by the foreign predicate files (pl_features,
// pl_size, pl_support, pl_curved).

#include "scene_data.hpp"
#include "scene_errors.hpp"

#include <SWI-cpp2.h>

#include <cstddef>
#include <string>

namespace plocrl::foreign {

[[noreturn]] inline void instantiation_error() {
  throw PlException(PlCompound("error", PlTermv(PlTerm_atom("instantiation_error"), PlTerm_var())));
}

// The UTF-8 text of an atom.
inline std::string atom_string(atom_t a) {
  std::size_t len = 0;
  char* s = nullptr;
  PlCheck(PL_atom_mbchars(a, &len, &s, REP_UTF8 | CVT_EXCEPTION));
  return std::string(s, len);
}

// A region term's scene atom and number: instantiation_error for an
// unbound region or part, type_error(region, R) for another shape (the
// error checks run only when the shape is wrong: a cached query pays for
// the functor test and two argument reads).
inline void region_parts(term_t region, atom_t& id, long& n) {
  static const functor_t region_functor = PL_new_functor(PL_new_atom("r"), 2);
  if (PL_is_functor(region, region_functor)) {
    const term_t args = PL_new_term_refs(2);
    _PL_get_arg(1, region, args);
    _PL_get_arg(2, region, args + 1);
    // PL_get_long() also takes a float with an integer value: not a region.
    if (PL_is_atom(args) && PL_is_integer(args + 1) && PL_get_atom(args, &id) && PL_get_long(args + 1, &n)) return;
    if (PL_is_variable(args) || PL_is_variable(args + 1)) instantiation_error();
    if (PL_is_atom(args) && PL_is_integer(args + 1)) {
      PlCheck(PL_get_long_ex(args + 1, &n));  // an integer past a long: representation_error
      PlCheck(PL_get_atom(args, &id));
      return;
    }
    throw PlTypeError("region", PlTerm_term_t(region));
  }
  if (PL_is_variable(region)) instantiation_error();
  throw PlTypeError("region", PlTerm_term_t(region));
}

// The 0-based index of region n of a scene: existence_error(region, ...)
// past its regions.
inline std::size_t region_index(atom_t id, const SceneData& scene, long n) {
  if (n < 1 || std::size_t(n) > scene.region_count()) throw UnknownRegion(atom_string(id), n, scene.region_count());
  return std::size_t(n - 1);
}

}  // namespace plocrl::foreign
