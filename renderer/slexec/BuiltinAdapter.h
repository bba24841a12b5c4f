#pragma once
// Builtins written as plain per-point C++ functions, run over a batch: lanewise<F> reads F's
// arguments from the instruction's slots at each active point (float, Vec3f, Matrix16, a
// string, or float* / Vec3f* for outputs), and stores its result. A first parameter of type
// Lane gives the function its point's globals and shading context.
#include <array>
#include <span>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "renderer/slexec/Exec.h"

namespace ribfarm::slexec {

struct Lane {
  Exec& x;
  const Instruction& in;
  int lane;
  ShadingContext& ctx() const { return x.ctx(lane); }
  ShadingGlobals& g() const { return x.g(lane); }
  // The lights at the point (after lightPoints).
  std::span<const shading::LightSample> lights() const { return x.lights[size_t(lane)]; }
};

namespace detail {

// Values by value, strings by reference to their register.
template <class T>
using ArgumentOf = std::conditional_t<std::is_same_v<std::remove_cvref_t<T>, std::string>, const std::string&, std::remove_cvref_t<T>>;

// An argument's slot and its values in the batch, taken once before the loop over points.
struct Argument {
  int slot = -1;
  Operand values{nullptr, 0};
};
inline Argument argumentOf(const Exec& x, int slot) { return {slot, slot >= 0 ? x.operand(slot) : Operand{nullptr, 0}}; }

template <class T>
ArgumentOf<T> argument(Exec& x, const Argument& a, int lane) {
  using U = std::remove_cvref_t<T>;
  if constexpr (std::is_same_v<U, float>) return a.values.f(lane);
  else if constexpr (std::is_same_v<U, Vec3f>) return a.values.v(lane);
  else if constexpr (std::is_same_v<U, Matrix16>) return x.m(a.slot, lane);
  else if constexpr (std::is_same_v<U, std::string>) return x.str(a.slot);
  else if constexpr (std::is_same_v<U, float*>) return a.values.at(lane);
  else if constexpr (std::is_same_v<U, Vec3f*>) return reinterpret_cast<Vec3f*>(a.values.at(lane));
  else static_assert(sizeof(U) == 0, "unsupported builtin argument type");
}

template <class R>
void store(Exec& x, const Argument& result, int lane, const R& value) {
  if constexpr (std::is_same_v<R, float>) result.values.setF(lane, value);
  else if constexpr (std::is_same_v<R, Vec3f>) result.values.setV(lane, value);
  else if constexpr (std::is_same_v<R, Matrix16>) x.setM(result.slot, lane, value);
  else if constexpr (std::is_same_v<R, std::string>) x.setStr(result.slot, value);
  else static_assert(sizeof(R) == 0, "unsupported builtin result type");
}

template <class F>
struct Traits;
template <class R, class... A>
struct Traits<R (*)(A...)> {
  using Result = R;
  using Args = std::tuple<A...>;
};

template <auto F, class R, class... A, size_t N, size_t... I>
void callAt(Exec& x, const Instruction& in, const std::array<Argument, N>& args, const Argument& result, int lane,
            std::index_sequence<I...>) {
  constexpr bool withLane = sizeof...(A) > 0 && std::is_same_v<std::remove_cvref_t<std::tuple_element_t<0, std::tuple<A..., int>>>, Lane>;
  if constexpr (withLane) {
    Lane env{x, in, lane};
    if constexpr (std::is_void_v<R>)
      F(env, argument<std::tuple_element_t<I + 1, std::tuple<A...>>>(x, args[I], lane)...);
    else
      store(x, result, lane, F(env, argument<std::tuple_element_t<I + 1, std::tuple<A...>>>(x, args[I], lane)...));
  } else {
    if constexpr (std::is_void_v<R>)
      F(argument<A>(x, args[I], lane)...);
    else
      store(x, result, lane, F(argument<A>(x, args[I], lane)...));
  }
}

template <auto F, class R, class... A>
void lanewiseImpl(Exec& x, const Instruction& in, Mask m, R (*)(A...)) {
  constexpr bool withLane = sizeof...(A) > 0 && std::is_same_v<std::remove_cvref_t<std::tuple_element_t<0, std::tuple<A..., int>>>, Lane>;
  constexpr size_t n = withLane ? sizeof...(A) - 1 : sizeof...(A);
  std::array<Argument, n> args;
  for (size_t i = 0; i < n; ++i) args[i] = argumentOf(x, in.args[i]);
  const Argument result = argumentOf(x, in.dst);
  forResult(x, in, m, [&](int lane) { callAt<F, R, A...>(x, in, args, result, lane, std::make_index_sequence<n>{}); });
}

}  // namespace detail

template <auto F>
void lanewise(Exec& x, const Instruction& in, Mask m) {
  detail::lanewiseImpl<F>(x, in, m, F);
}

// Builtins of one argument written as a kernel over many points (a vectorised loop):
// F(arguments, results) gets the active points' arguments in lane order, once a batch.
template <class A, class R, void (*F)(std::span<const A>, std::span<R>)>
void overLanes(Exec& x, const Instruction& in, Mask m) {
  std::array<A, kMaxBatch> arguments;
  std::array<R, kMaxBatch> results;
  std::array<int, kMaxBatch> lanes;
  size_t n = 0;
  const detail::Argument from = detail::argumentOf(x, in.args[0]), to = detail::argumentOf(x, in.dst);
  forResult(x, in, m, [&](int lane) {
    lanes[n] = lane;
    arguments[n++] = detail::argument<A>(x, from, lane);
  });
  F(std::span<const A>(arguments.data(), n), std::span<R>(results.data(), n));
  for (size_t i = 0; i < n; ++i) detail::store(x, to, lanes[i], results[i]);
}

}  // namespace ribfarm::slexec
