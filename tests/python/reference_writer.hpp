// What tests/python holds the Python modules against: every kernel of a generated C++ header, found in its tables
// (kernel_tables.hpp) and called as tests/c calls it, at `configurations` seeded configurations, written as raw
// files for NumPy; with --simd also every _batch function, called as tests/simd calls it. python_reference (the
// main of reference_main.cpp) writes each chain its translation unit registered (reference.cpp.in).
#pragma once

#include "c_checker.hpp"
#include "kernel_tables.hpp"
#include "simd_checker.hpp"

#include <Eigen/Core>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace kingen::python_tests {

inline constexpr int configurations = 1000;

// Writes one chain's files into a directory.
using Writer = void (*)(const std::string& dir);

// The chains to write, by module name.
inline std::map<std::string, Writer>& writers() {
    static std::map<std::string, Writer> all;
    return all;
}

inline bool register_writer(const std::string& module, Writer writer) { return writers().emplace(module, writer).second; }

template <class T>
void write_file(const std::string& path, const std::vector<T>& values) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T)));
    if (!out) throw std::runtime_error("cannot write " + path);
}

// q and qd uniform in [-pi, pi], every tenth q axis-aligned (multiples of pi/2: the orientations' singular sets).
template <int dof>
struct Configurations {
    std::vector<Eigen::Matrix<double, dof, 1>> q, qd;

    Configurations() {
        std::mt19937_64 rng(20261216);
        std::uniform_real_distribution<double> angle(-EIGEN_PI, EIGEN_PI);
        for (int n = 0; n < configurations; ++n) {
            Eigen::Matrix<double, dof, 1> at, rate;
            for (int j = 0; j < dof; ++j) at[j] = angle(rng), rate[j] = angle(rng);
            if (n % 10 == 0) at = (at * (2 / EIGEN_PI)).array().round() * (EIGEN_PI / 2);
            q.push_back(at);
            qd.push_back(rate);
        }
    }

    // In memory order: configuration after configuration, (configurations, dof) for NumPy.
    static std::vector<double> flat(const std::vector<Eigen::Matrix<double, dof, 1>>& v) {
        std::vector<double> out;
        for (const auto& x : v) out.insert(out.end(), x.data(), x.data() + dof);
        return out;
    }
};

// <dir>/joint_names.txt, one a line; limits.f64: the lower, upper and velocity limits; mimic_joints.txt: per mimic
// joint a line "<name> <master> <multiplier> <offset>"; each as the header has it.
template <class Names, class Limits, class Mimics>
void write_joints(const std::string& dir, const Names& joint_names, const Limits& lower, const Limits& upper,
                  const Limits& velocity, const Mimics& mimics) {
    std::ofstream names(dir + "/joint_names.txt");
    for (const auto& name : joint_names) names << name << "\n";
    std::ofstream mimic(dir + "/mimic_joints.txt");
    mimic.precision(17);
    for (const auto& m : mimics) mimic << m.name << " " << m.master << " " << m.multiplier << " " << m.offset << "\n";
    std::vector<double> limits;
    for (const Limits* l : {&lower, &upper, &velocity}) limits.insert(limits.end(), l->begin(), l->end());
    write_file(dir + "/limits.f64", limits);
}

// <dir>/q.f64, qd.f64; per kernel <name>.f64 (its outputs one after the other, each in Eigen's column-major
// order, configuration after configuration) and <name>.singular.u8; tables.txt, "<kind> <name> <target>" of
// each in table order; descriptor.txt, the header's `kernels`: per kernel a line of tab-separated name, target,
// variant, takes_velocity (0 or 1) and "<name> <rows> <cols>" of each output.
template <class Kin>
void write_kernels(const std::string& dir) {
    constexpr int dof = Kin::dof;
    const Configurations<dof> c;
    write_file(dir + "/q.f64", c.flat(c.q));
    write_file(dir + "/qd.f64", c.flat(c.qd));
    std::ofstream descriptor(dir + "/descriptor.txt");
    for (const auto& k : Kin::kernels) {
        descriptor << k.name << "\t" << k.target << "\t" << k.variant << "\t" << k.takes_velocity;
        for (int i = 0; i < k.output_count; ++i)
            descriptor << "\t" << k.outputs[i].name << " " << k.outputs[i].rows << " " << k.outputs[i].cols;
        descriptor << "\n";
    }
    std::ofstream tables(dir + "/tables.txt");
    kernel_tests::for_each_table<typename Kin::template Tables<double>>([&](const auto& table) {
        for (const auto& entry : table.entries) {
            std::vector<double> values;
            std::vector<std::uint8_t> singular;
            for (int n = 0; n < configurations; ++n) {
                const c_tests::Result r = c_tests::call<typename Kin::Params>(entry.function, c.q[n], c.qd[n]);
                values.insert(values.end(), r.a.begin(), r.a.end());
                values.insert(values.end(), r.b.begin(), r.b.end());
                singular.push_back(r.singular);
            }
            write_file(dir + "/" + std::string(entry.name) + ".f64", values);
            write_file(dir + "/" + std::string(entry.name) + ".singular.u8", singular);
            tables << table.name << " " << entry.name << " " << entry.target << "\n";
        }
    });
}

// Per _batch function of the --simd header Batch (KINGEN_TEST_BATCH_HEADER), <dir>/<kernel>.batch.f64, laid out as
// <kernel>.f64, all configurations in one call.
template <class Batch, int dof>
void write_batches(const std::string& dir) {
    const Configurations<dof> c;
    kernel_tests::for_each_batch_table<Batch>([&](const auto& table) {
        for (const auto& entry : table.entries) {
            std::vector<double> values;
            for (const Eigen::VectorXd& each : simd_tests::call_batch(entry.function, c.q))
                values.insert(values.end(), each.data(), each.data() + each.size());
            write_file(dir + "/" + std::string(entry.name) + ".batch.f64", values);
        }
    });
}

}  // namespace kingen::python_tests
