// A generated header as the tests see it: its per-kind tables (<kind>_kernels<S>, <kind>_batch_kernels) named
// kind by kind, for visiting them all, and the model it was generated from. Every header has every table (empty
// where the chain has no kernel of its kind), so the tests need to know nothing about a spec. The namespace of a
// header cannot be a template argument, so a test translation unit states its header with
// KINGEN_TEST_HEADER(Name, ns).
#pragma once

#include "kingen/model/build.hpp"

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <string_view>

// Every kind (every header has its table <kind>_kernels<S>), in the header's order (X(a, kind) per kind). Each
// kind once as the C++ identifier of its table, which descriptor_checker.hpp holds against ir::all_kinds.
#define KINGEN_TEST_KINDS(X, a)                                                                                 \
    X(a, pose) X(a, position) X(a, jacobian) X(a, body_jacobian) X(a, jacobian_dot_qdot) X(a, pose_and_jacobian) \
    X(a, position_and_jacobian) X(a, euler_angles) X(a, quaternion) X(a, axis_angle) X(a, constraints)          \
    X(a, constraint_jacobian) X(a, constraint_bias)
// The kinds with a table <kind>_batch_kernels in every --simd header, likewise; batch_table_checker.hpp holds them
// against emit::batchable_kind.
#define KINGEN_TEST_BATCH_KINDS(X, a)                                                                             \
    X(a, pose) X(a, position) X(a, jacobian) X(a, body_jacobian) X(a, pose_and_jacobian) X(a, position_and_jacobian) \
    X(a, quaternion) X(a, constraints) X(a, constraint_jacobian)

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

// Calls visit(T::<kind>()...) for every kind's <kind>_kernels table, of several headers' Tables at once.
template <class... T, class Visit>
void for_each_table(Visit&& visit) {
#define KINGEN_TEST_VISIT(unused, kind) visit(T::kind()...);  // here and in for_each_batch_table
    KINGEN_TEST_KINDS(KINGEN_TEST_VISIT, )
}

// Calls visit(T::<kind>()...) for every kind with a <kind>_batch_kernels table: the first T a --simd header's
// batch tables (KINGEN_TEST_BATCH_HEADER), the rest other headers' Tables.
template <class... T, class Visit>
void for_each_batch_table(Visit&& visit) {
    KINGEN_TEST_BATCH_KINDS(KINGEN_TEST_VISIT, )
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
        static constexpr int dof = ns::dof;                                                                   \
        static constexpr const auto& joint_names = ns::joint_names;                                           \
        static constexpr const auto& kernels = ns::kernels;                                                   \
        using Params = ns::Params;                                                                            \
        template <class S>                                                                                    \
        struct Tables {                                                                                       \
            KINGEN_TEST_KINDS(KINGEN_TEST_TABLE, ns)                                                          \
        };                                                                                                    \
    }

// struct Name: a function <kind>() giving the KindTable of each _batch table of the --simd namespace ns.
#define KINGEN_TEST_BATCH_HEADER(Name, ns)                   \
    struct Name {                                            \
        KINGEN_TEST_BATCH_KINDS(KINGEN_TEST_BATCH_TABLE, ns) \
    }
