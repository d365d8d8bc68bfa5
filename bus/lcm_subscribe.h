#pragma once
// subscribe_member(): subscribes a member function to an LCM channel through LCM's plain
// function-pointer subscribeFunction(), never through LCM's member-function subscribe().
//
// Why: LCM 1.3.1's member-function subscription calls the handler as
// `(subs->handler->*subs->handlerMethod)(...)` (lcm-cpp-impl.hpp:108). GCC 12 miscompiles that
// pointer-to-member call under -fsanitize=vptr (part of -fsanitize=undefined): in the branch
// for a non-virtual member it loads the object and the method from a null base instead of
// `subs` (objdump of the instrumented cb_func: `mov 0x0,%rcx` ... `mov 0x18,%rbp`), so the
// handler runs with a wrong `this`. Under ASan+UBSan that was the heap-buffer-overflow read in
// Participant::on_tick (a `this` pointing into LCM's 48-byte glib subscription record) and the
// vptr report "does not point to an object of type LCMMHUntypedSubscription"; under UBSan
// alone a SIGSEGV. Release builds were not affected (no instrumentation, the code is right).
// Here the member is a template argument: the call is a direct call, with no runtime
// pointer-to-member dispatch for the compiler to get wrong; same behaviour in every build.
#include <lcm/lcm-cpp.hpp>

#include <string>

namespace rcll::bus {

template <class T, void (T::*Handler)(const lcm::ReceiveBuffer*, const std::string&)>
void call_member(const lcm::ReceiveBuffer* rbuf, const std::string& channel, T* self) {
  (self->*Handler)(rbuf, channel);
}

/// `lcm.subscribe(channel, &T::Handler, self)` without LCM's member-function dispatch (above).
template <class T, void (T::*Handler)(const lcm::ReceiveBuffer*, const std::string&)>
lcm::Subscription* subscribe_member(lcm::LCM& lcm, const std::string& channel, T* self) {
  return lcm.subscribeFunction(channel, &call_member<T, Handler>, self);
}

}  // namespace rcll::bus
