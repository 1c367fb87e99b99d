#pragma once
// Small conversions between Prolog terms and C++ values, UTF-8 throughout
// (bin names contain '±'; SWI-cpp2.h 9.0.4's std::string constructors are
// Latin-1).

#include <SWI-cpp2.h>

#include <cstddef>
#include <string>

namespace plocrl::foreign {

// The text of an atom or string. Raises type_error(text, T) otherwise.
inline std::string text_of(const PlTerm& t) { return t.get_nchars(CVT_ATOM | CVT_STRING | REP_UTF8 | BUF_STACK); }

// The text of an atom. Raises type_error(atom, T) otherwise.
inline std::string atom_text(const PlTerm& t) { return t.get_nchars(CVT_ATOM | REP_UTF8 | BUF_STACK); }

inline bool unify_atom(const PlTerm& t, const std::string& s) {
  return PL_unify_chars(t.C_, PL_ATOM | REP_UTF8, s.size(), s.data());
}

inline PlTerm atom_term(const std::string& s) {
  PlTerm_var t;
  PlCheck(PL_put_chars(t.C_, PL_ATOM | REP_UTF8, s.size(), s.data()));
  return t;
}

// An integer in a C++ long. Raises type_error(integer, T) otherwise.
inline long integer_of(const PlTerm& t) {
  long v = 0;
  PlCheck(PL_get_long_ex(t.C_, &v));
  return v;
}

// Raises type_error(list, T) for a cyclic list, whose walk would never end
// (a partial or improper list is the walk's own error, at its end).
inline void require_acyclic(term_t t) {
  std::size_t len = 0;
  if (PL_skip_list(t, 0, &len) == PL_CYCLIC_TERM) throw PlTypeError("list", PlTerm_term_t(t));
}

// For the hot walks of region sets (millions a run): the cycle check runs
// once, when a walk passes a length no real list reaches.
inline void check_cycle_at(std::size_t step, term_t list) {
  if (step == (std::size_t(1) << 16)) require_acyclic(list);
}

}  // namespace plocrl::foreign
