#pragma once
// Turning the core's C++ exceptions into ISO error terms (STYLE.md "Foreign
// layer"): SWI-cpp2.h 9.0.4's PREDICATE wrapper only handles bad_alloc,
// PlFail and PlException, so every predicate body runs inside
// translate_errors(), which rethrows anything else as a PlException.
//
//   InputError, kind missing       existence_error(file, File)
//   InputError, kind unreadable    permission_error(open, source_sink, File)
//   InputError, kind malformed     domain_error(scene_file, File)
//   UnknownScene                   existence_error(scene, Id)
//   UnknownRegion                  existence_error(region, r(Id, N))
//   std::invalid_argument          domain_error(plocrl_parameters, Message)
//   other std::exception           system_error(Message)
//
// The context is context(_, Message) with the core's "FILE: reason" text.

#include "scene_errors.hpp"

#include <SWI-cpp2.h>

#include <stdexcept>
#include <string>

namespace plocrl::foreign {

// The error term for the exception being handled (call inside a catch).
[[noreturn]] void rethrow_as_prolog();

// Runs body() and returns its result; core exceptions become PlException.
template <class Body>
foreign_t translate_errors(Body&& body) {
  try {
    return body();
  } catch (const PlFail&) {
    throw;
  } catch (const PlException&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception&) {
    rethrow_as_prolog();
  }
}

}  // namespace plocrl::foreign
