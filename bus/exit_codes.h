#pragma once
// The one table of exit codes, shared by rcll-bench, the component executables and scripts/.
namespace rcll {

enum ExitCode : int {
  kExitOk = 0,             // game played to its end (or command succeeded)
  kExitFailure = 1,        // command ran but its check failed (e.g. layout check found a violation, expectation unmet)
  kExitBadInput = 2,       // bad CLI argument, scenario, layout, PDDL: message names file, line, key
  kExitComponentDied = 3,  // a component process crashed or was declared dead (sim or refbox: game aborted)
  kExitBusError = 4,       // lockstep bus failure: lost message, master gone, transport error
  kExitNamespace = 5,      // could not create the private network namespace
  kExitInterrupted = 6,    // rcll-bench got SIGINT/SIGTERM; every child was stopped
  kExitInternal = 70,      // a bug: an internal invariant failed
};

}  // namespace rcll
