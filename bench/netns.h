#pragma once
// The private network namespace of a multi-process game (platform.md): only loopback, with a
// multicast route on lo, so udpm:// traffic never leaves the machine and parallel games never
// hear each other.
namespace rcll::bench {

/// Moves the calling process (and its future children) into a new network namespace (and a
/// user namespace when not root), brings lo up and routes 224.0.0.0/4 to it; sets
/// RCLL_BENCH_NETNS=1. Throws bus::BusError(kExitNamespace) naming what failed.
void enter_private_netns();

}  // namespace rcll::bench
