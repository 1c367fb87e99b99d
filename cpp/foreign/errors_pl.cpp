#include "errors_pl.hpp"

#include "errors.hpp"

namespace plocrl::foreign {

namespace {

PlTerm error_term(const PlTerm& formal, const std::string& message) {
  return PlCompound("error",
                    PlTermv(formal, PlCompound("context", PlTermv(PlTerm_var(), PlTerm_string(message)))));
}

PlTerm text_atom(const std::string& s) { return PlTerm_atom(s); }

}  // namespace

void rethrow_as_prolog() {
  try {
    throw;
  } catch (const InputError& e) {
    const PlTerm file = text_atom(e.file());
    if (e.kind() == InputError::Kind::missing)
      throw PlException(error_term(PlCompound("existence_error", PlTermv(PlTerm_atom("file"), file)), e.what()));
    if (e.kind() == InputError::Kind::unreadable)
      throw PlException(error_term(
          PlCompound("permission_error", PlTermv(PlTerm_atom("open"), PlTerm_atom("source_sink"), file)), e.what()));
    throw PlException(error_term(PlCompound("domain_error", PlTermv(PlTerm_atom("scene_file"), file)), e.what()));
  } catch (const UnknownScene& e) {
    throw PlException(
        error_term(PlCompound("existence_error", PlTermv(PlTerm_atom("scene"), text_atom(e.id()))), e.what()));
  } catch (const UnknownRegion& e) {
    const PlTerm region = PlCompound("r", PlTermv(text_atom(e.id()), PlTerm_integer(e.number())));
    throw PlException(error_term(PlCompound("existence_error", PlTermv(PlTerm_atom("region"), region)), e.what()));
  } catch (const std::invalid_argument& e) {
    throw PlException(error_term(
        PlCompound("domain_error", PlTermv(PlTerm_atom("plocrl_parameters"), PlTerm_string(e.what()))), e.what()));
  } catch (const std::exception& e) {
    throw PlException(error_term(PlCompound("system_error", PlTermv(PlTerm_string(e.what()))), e.what()));
  }
}

}  // namespace plocrl::foreign
