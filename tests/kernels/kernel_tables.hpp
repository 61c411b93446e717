// A generated header as the tests see it: its per-kind tables (<kind>_kernels<S>, <kind>_batch_kernels) named
// kind by kind, for visiting them all, and the model it was generated from. The namespace of a header cannot be a
// template argument, so a test translation unit states its header with KINGEN_TEST_HEADER(Name, ns) after
// defining KERNEL_TEST_LOOPS (1: the chain has loops, so the loop tables exist) and KERNEL_TEST_JOINTS (1: it has
// joints, so the _batch tables of a --simd header exist); both are checked against the header.
#pragma once

#include "kingen/model/build.hpp"

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <string_view>

// Every kind whose table <kind>_kernels<S> every header has, in the header's order (X(a, kind) per kind); then
// the loop kinds, tabulated only by chains with loops. Each kind once as the C++ identifier of its table, which
// descriptor_checker.hpp holds against ir::all_kinds.
#define KINGEN_TEST_KINDS(X, a)                                                                                 \
    X(a, pose) X(a, position) X(a, jacobian) X(a, body_jacobian) X(a, jacobian_dot_qdot) X(a, pose_and_jacobian) \
    X(a, position_and_jacobian) X(a, euler_angles) X(a, quaternion) X(a, axis_angle)
#define KINGEN_TEST_LOOP_KINDS(X, a) X(a, constraints) X(a, constraint_jacobian) X(a, constraint_bias)
// The kinds with a table <kind>_batch_kernels in a --simd header of a chain with joints, likewise.
#define KINGEN_TEST_BATCH_KINDS(X, a)                                                                             \
    X(a, pose) X(a, position) X(a, jacobian) X(a, body_jacobian) X(a, pose_and_jacobian) X(a, position_and_jacobian) \
    X(a, quaternion)
#define KINGEN_TEST_LOOP_BATCH_KINDS(X, a) X(a, constraints) X(a, constraint_jacobian)

namespace kingen::kernel_tests {

// One table of a header: the kind's name (its table's, <name>_kernels), the kind as the header's KernelKind, and
// the entries {name, target, function}.
template <class Kind, class Entries>
struct KindTable {
    std::string_view name;
    Kind kind;
    const Entries& entries;
};

template <class Kind, class Entries>
constexpr KindTable<Kind, Entries> kind_table(std::string_view name, Kind kind, const Entries& entries) {
    return {name, kind, entries};
}

// Whether a header's descriptor `kernels` lists a kernel of `kind`.
template <class Kernels, class Kind>
constexpr bool has_kind(const Kernels& kernels, Kind kind) {
    for (const auto& k : kernels)
        if (k.kind == kind) return true;
    return false;
}

// Calls visit(T::<kind>()...) for every kind with a <kind>_kernels table, of several headers' Tables at once
// (the first's `loops` says whether they have the loop tables).
template <class T0, class... T, class Visit>
void for_each_table(Visit&& visit) {
#define KINGEN_TEST_VISIT(unused, kind) visit(T0::kind(), T::kind()...);  // here and in for_each_batch_table
    KINGEN_TEST_KINDS(KINGEN_TEST_VISIT, )
    if constexpr (T0::loops) { KINGEN_TEST_LOOP_KINDS(KINGEN_TEST_VISIT, ) }
}

// Calls visit(T0::<kind>(), T::<kind>()...) for every kind with a <kind>_batch_kernels table: T0 a --simd header's
// batch tables (KINGEN_TEST_BATCH_HEADER), T other headers' Tables.
template <class T0, class... T, class Visit>
void for_each_batch_table(Visit&& visit) {
    KINGEN_TEST_BATCH_KINDS(KINGEN_TEST_VISIT, )
    if constexpr (T0::loops) { KINGEN_TEST_LOOP_BATCH_KINDS(KINGEN_TEST_VISIT, ) }
#undef KINGEN_TEST_VISIT
}

// The function of `table`'s entry for `target`, or nullptr.
template <class Table>
auto function_for(const Table& table, std::string_view target) -> decltype(table.entries.begin()->function) {
    for (const auto& entry : table.entries)
        if (entry.target == target) return entry.function;
    return nullptr;
}

// The model of the spec a header was generated from; they must agree on the joints, in order.
template <class Kin>
model::Model load_model(const std::string& spec) {
    model::Model m = model::load(spec);
    REQUIRE(m.dof() == Kin::dof);
    for (int i = 0; i < Kin::dof; ++i) CHECK(Kin::joint_names[static_cast<std::size_t>(i)] == m.joints[i].name);
    return m;
}

}  // namespace kingen::kernel_tests

#if KERNEL_TEST_LOOPS
#define KINGEN_TEST_LOOP_TABLES(X, a) KINGEN_TEST_LOOP_KINDS(X, a)
#define KINGEN_TEST_LOOP_BATCH_TABLES(X, a) KINGEN_TEST_LOOP_BATCH_KINDS(X, a)
#else
#define KINGEN_TEST_LOOP_TABLES(X, a)
#define KINGEN_TEST_LOOP_BATCH_TABLES(X, a)
#endif

// Functions, not variables: a table is instantiated, with every kernel it points to, only where a test uses it.
#define KINGEN_TEST_TABLE(ns, kind)                                                                  \
    static constexpr auto kind() {                                                                   \
        return ::kingen::kernel_tests::kind_table(#kind, ns::KernelKind::kind, ns::kind##_kernels<S>); \
    }
#define KINGEN_TEST_BATCH_TABLE(ns, kind)                                                              \
    static constexpr auto kind() {                                                                     \
        return ::kingen::kernel_tests::kind_table(#kind, ns::KernelKind::kind, ns::kind##_batch_kernels); \
    }

// struct Name: what the checkers read from namespace ns: dof, joint_names, Params, the descriptor `kernels`, and
// Tables<S> with a function <kind>() giving the KindTable of each table of scalar type S.
#define KINGEN_TEST_HEADER(Name, ns)                                                                          \
    struct Name {                                                                                             \
        static_assert(::kingen::kernel_tests::has_kind(ns::kernels, ns::KernelKind::constraints) ==           \
                          static_cast<bool>(KERNEL_TEST_LOOPS),                                               \
                      "tests/CMakeLists.txt: loop_specs must name exactly the specs with loops");             \
        static_assert((ns::dof > 0) == static_cast<bool>(KERNEL_TEST_JOINTS),                                 \
                      "tests/CMakeLists.txt: jointless_specs must name exactly the specs without joints");   \
        static constexpr int dof = ns::dof;                                                                   \
        static constexpr const auto& joint_names = ns::joint_names;                                           \
        static constexpr const auto& kernels = ns::kernels;                                                   \
        using Params = ns::Params;                                                                            \
        template <class S>                                                                                    \
        struct Tables {                                                                                       \
            static constexpr bool loops = KERNEL_TEST_LOOPS;                                                  \
            KINGEN_TEST_KINDS(KINGEN_TEST_TABLE, ns)                                                          \
            KINGEN_TEST_LOOP_TABLES(KINGEN_TEST_TABLE, ns)                                                    \
        };                                                                                                    \
    }

// struct Name: a function <kind>() giving the KindTable of each _batch table of the --simd namespace ns (chains with
// joints only).
#define KINGEN_TEST_BATCH_HEADER(Name, ns)                             \
    struct Name {                                                      \
        static constexpr bool loops = KERNEL_TEST_LOOPS;               \
        KINGEN_TEST_BATCH_KINDS(KINGEN_TEST_BATCH_TABLE, ns)           \
        KINGEN_TEST_LOOP_BATCH_TABLES(KINGEN_TEST_BATCH_TABLE, ns)     \
    }
