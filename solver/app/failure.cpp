#include "failure.hpp"

#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include "fvpm/errors.hpp"
#include "fvpm/geometry.hpp"

namespace {

int say(int code, std::string_view prefix, const char* what) {
  std::cerr << prefix << (prefix.empty() ? "" : ": ") << what << "\n";
  return code;
}

}  // namespace

int report_failure(std::string_view command, std::string_view subject) noexcept {
  const std::string name = command.empty() ? std::string("fvpm") : "fvpm " + std::string(command);
  try {
    throw;
  } catch (const fvpm::GeometryError& e) {
    return say(fvpm::exit_bad_input, subject, e.what());
  } catch (const fvpm::InputError& e) {  // names its file, line and key
    return say(fvpm::exit_bad_input, "", e.what());
  } catch (const fvpm::IoError& e) {  // names its path
    return say(fvpm::exit_io, "", e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    return say(fvpm::exit_io, name, e.what());
  } catch (const fvpm::InstabilityError& e) {
    return say(fvpm::exit_unstable, subject, e.what());
  } catch (const std::bad_alloc&) {
    return say(fvpm::exit_io, name, "out of memory: the machine could not give the memory this needs");
  } catch (const std::exception& e) {
    return say(fvpm::exit_internal, name,
               (std::string("internal error (a bug: please report it with the command and its input): ") + e.what()).c_str());
  } catch (...) {
    return say(fvpm::exit_internal, name, "internal error (a bug: please report it with the command and its input)");
  }
}
