#pragma once
// The registries of the case keys: the flight case's (the one case file that `evtol fly`,
// `tune`, `mesh` and `propcal` read) and `evtol flow`'s (flow_case_keys.cpp): each key's name,
// kind, unit, accepted values, what it means and whether a restart from a checkpoint may change
// it. The readers take a key's bounds from here, so the
// checks, the key reference (`evtol keys`, docs/case-keys.md) and the restart rule
// (fsi/checkpoint.hpp) cannot drift apart. Defaults are not kept here: they are the settings
// structs' own (the libraries' defaults), and CaseFile records them as the readers pass them.
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "case_file.hpp"

namespace evtol::app {

enum class KeyKind { number, integer, boolean, choice, text, vector3, numbers };

[[nodiscard]] std::string_view to_string(KeyKind kind);

/// Whether a restart from a checkpoint may run with another value of the key.
enum class OnRestart {
  refuse,      // changes the numbers of the flight: a restart with another value is refused
  may_change,  // nothing before the end depends on it (the end time, how often files are written)
  not_flown,   // read with the case but not used by the flight (`evtol propcal`'s keys)
};

struct KeySpec {
  std::string name;                  // dotted: "cfd.courant"
  KeyKind kind = KeyKind::number;
  std::string unit;                  // SI, "" for a pure number, "L" for lengths in L
  Bounds bounds;                     // numbers, integers and the elements of vectors and arrays
  std::vector<std::string> choices;  // KeyKind::choice
  OnRestart restart = OnRestart::refuse;
  std::string what;                  // one line for the key reference
  // The accepted values depend on the rest of the case (an x inside the mesh's box): the reader
  // passes them, the reference states them in `what`.
  bool bounds_from_case = false;
  // A default that follows from the rest of the case ("the initial state"): the reference shows
  // this instead of a value.
  std::string default_from_case;
};

/// Every key of the flight case, in the order of the reference (by table).
[[nodiscard]] std::span<const KeySpec> flight_case_keys();

/// The key's entry, or null (CaseFile::Registry).
[[nodiscard]] const KeySpec* find_flight_case_key(std::string_view name);
/// The key's entry; std::logic_error for a name that is not registered (a reader's mistake,
/// which the tests that read the default case catch).
[[nodiscard]] const KeySpec& flight_case_key(std::string_view name);

/// Every key of `evtol flow`'s case, in the order of its reference. A segment written in angle
/// brackets (`boundary.<tag>.kind`, `domain.<name>.rate`, `initial.region.<n>.rho`) stands for
/// any one segment.
[[nodiscard]] std::span<const KeySpec> flow_case_keys();
/// The flow key's entry (matching the angle-bracket segments), or null (CaseFile::Registry).
[[nodiscard]] const KeySpec* find_flow_case_key(std::string_view name);
/// The flow key's entry; std::logic_error for a name that is not registered.
[[nodiscard]] const KeySpec& flow_case_key(std::string_view name);
/// The flow keys' reference as Markdown (docs/flow-case-keys.md), the defaults as the readers
/// passed them in `cases` (a key's default from the first case that recorded one).
[[nodiscard]] std::string flow_case_key_reference(const std::vector<const CaseFile*>& cases);

/// The key reference as Markdown (docs/case-keys.md): one table per case table, with each
/// key's kind, unit, default (as the readers pass it when `c` read the case; "required" for a
/// key without one), accepted values, restart rule and meaning.
[[nodiscard]] std::string case_key_reference(const CaseFile& c);

/// A reference table per case table of `specs`: key, kind, unit, default (`default_of`, else
/// "required"), accepted values, the restart rule when `restart`, meaning.
[[nodiscard]] std::string key_reference(std::span<const KeySpec> specs,
                                        const std::function<std::optional<std::string>(const KeySpec&)>& default_of,
                                        bool restart);

}  // namespace evtol::app
