#include "kingen/emit/python_support.hpp"

namespace kingen::emit {
namespace {

constexpr const char* support = R"support(
namespace py = pybind11;

using Params = chain::Params;
constexpr int dof = chain::dof;
constexpr int constraint_count = chain::constraint_count;
using Joints = Eigen::Matrix<double, dof, 1>;
static_assert(dof == 0 || sizeof(Joints) == dof * sizeof(double), "N configurations are an (N, dof) array of Joints");

// A kernel at q[0], ..., q[count - 1] (and qd[0], ...): result k of configuration i, row-major, into out[k] from i
// times its size on, and its singular flag into singular[i].
using Evaluate = void (*)(const Joints* q, const Joints* qd, double* const* out, bool* singular, std::size_t count,
                          const Params& p);

// The entries of m, row-major, as configuration i of out.
template <class M>
void store(const M& m, double* out, std::size_t i) {
    double* entry = out + i * std::size_t(M::SizeAtCompileTime);
    for (int r = 0; r < M::RowsAtCompileTime; ++r)
        for (int c = 0; c < M::ColsAtCompileTime; ++c) *entry++ = m(r, c);
}

// One kernel as Python calls it.
struct Kernel {
    const chain::KernelInfo& info;                 // the header's descriptor: name, kind, target, outputs
    std::vector<std::vector<py::ssize_t>> shapes;  // each result's shape at one configuration
    bool reports_singular;                         // one more result: the singular flag
    Evaluate evaluate;                             // by the kernel, one configuration after the other
    Evaluate batch;                                // SIMD across configurations as its _batch function, or nullptr
    const char* batch_name;                        // that function's name, or nullptr
    const char* doc;
};

// Text of the header as a str, any byte that is not UTF-8 replaced (names from robot files).
py::str text(std::string_view s) {
    PyObject* decoded = PyUnicode_DecodeUTF8(s.data(), py::ssize_t(s.size()), "replace");
    if (decoded == nullptr) throw py::error_already_set();
    return py::reinterpret_steal<py::str>(decoded);
}

std::string name_of(std::string_view kernel) { return std::string(module_name) + "." + std::string(kernel); }

// A value's type as its users write it: float, numpy.ndarray, panda.Params.
std::string type_name(py::handle value) {
    const py::handle type = py::type::handle_of(value);
    const std::string module = py::str(type.attr("__module__")), name = py::str(type.attr("__qualname__"));
    return module == "builtins" ? name : module + "." + name;
}

std::string shape_text(const std::vector<py::ssize_t>& shape) {
    std::string out = "(";
    for (std::size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
    return out + (shape.size() == 1 ? ",)" : ")");
}

std::vector<py::ssize_t> shape_of(const py::array& a) { return {a.shape(), a.shape() + a.ndim()}; }

// NumPy's safe casts to float64: from booleans, integers, and floats of at most 64 bits.
bool casts_to_double(const py::dtype& type) {
    const char kind = type.kind();
    return kind == 'b' || kind == 'i' || kind == 'u' || (kind == 'f' && type.itemsize() <= 8);
}

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Argument `name` of `kernel` as a C-contiguous float64 array: converted (copied) unless one already, where NumPy
// casts it to float64 safely, else TypeError naming the shape it must have (`expected`).
Doubles doubles(std::string_view kernel, const char* name, py::handle value, const std::string& expected) {
    const py::array a = Doubles::check_(value) ? py::reinterpret_borrow<py::array>(value) : py::array::ensure(value);
    if (!a || !casts_to_double(a.dtype())) {
        const bool array = py::isinstance<py::array>(value);
        const std::string given = array ? "an array of " + std::string(py::str(a.dtype())) : type_name(value);
        throw py::type_error(name_of(kernel) + ": " + name + " must be float64, or of a type NumPy casts to it " +
                             "safely, of " + expected + "; not " + given);
    }
    Doubles out = Doubles::check_(a) ? py::reinterpret_borrow<Doubles>(a) : Doubles::ensure(a);
    if (!out) throw py::error_already_set();
    return out;
}

// The ValueError for argument `name` of `kernel` of another shape than `expected`.
py::value_error wrong_shape(std::string_view kernel, const char* name, const std::string& expected,
                            const py::array& a) {
    return py::value_error(name_of(kernel) + ": " + name + " must have " + expected + ", not " +
                           shape_text(shape_of(a)));
}

// What a kernel reads, q or qd: one configuration, shape (dof,), or N of them, shape (N, dof), as Joints.
struct Configurations {
    Doubles array;
    std::vector<Joints> copy;  // where the array's data is not aligned as Joints needs it, or holds no numbers
    const Joints* data = nullptr;
    std::size_t count = 1;
    bool batched = false;
};

// Argument `name` of kernel k, as doubles() converts it; of shape (dof,) or (N, dof), or with `like` of like's shape,
// else ValueError.
Configurations configurations(const Kernel& k, const char* name, py::handle value, const Configurations* like) {
    const std::string expected = like ? "q's shape, " + shape_text(shape_of(like->array))
                                      : "shape " + shape_text({dof}) + " or (N, " + std::to_string(dof) + ")";
    Doubles a = doubles(k.info.name, name, value, expected);
    const py::ssize_t rank = a.ndim(), rows = rank > 0 ? a.shape(0) : 0;
    const bool batched = rank == 2 && a.shape(1) == dof;
    const bool fits = like ? shape_of(a) == shape_of(like->array) : batched || (rank == 1 && rows == dof);
    if (!fits) throw wrong_shape(k.info.name, name, expected, a);
    Configurations c;
    c.array = std::move(a);
    c.batched = batched;
    c.count = batched ? std::size_t(rows) : 1;
    const double* data = c.array.data();
    if (dof == 0 || reinterpret_cast<std::uintptr_t>(data) % alignof(Joints) != 0) {
        c.copy.resize(c.count);
        if (dof > 0) std::memcpy(static_cast<void*>(c.copy.data()), data, c.count * sizeof(Joints));
        c.data = c.copy.data();
    } else {
        c.data = reinterpret_cast<const Joints*>(data);
    }
    return c;
}

// p: a Params of this module, or None for the spec's values. A copy: another thread may change p while the GIL is
// released.
Params params(std::string_view kernel, py::handle p) {
    if (p.is_none()) return Params{};
    if (!py::isinstance<Params>(p))
        throw py::type_error(name_of(kernel) + ": p must be a " + module_name + ".Params or None, not " + type_name(p));
    return p.cast<Params>();
}

// The results of k at q (and qd): one array, or a tuple of them with the singular flag last. N configurations are
// computed without the GIL, SIMD across them where the kernel has a _batch function.
py::object call(const Kernel& k, py::handle q_value, py::handle qd_value, py::handle p_value) {
    const Params p = params(k.info.name, p_value);
    const Configurations q = configurations(k, "q", q_value, nullptr);
    const Configurations qd = k.info.takes_velocity ? configurations(k, "qd", qd_value, &q) : Configurations{};
    std::vector<py::array_t<double>> results;
    std::vector<double*> out;
    for (std::vector<py::ssize_t> shape : k.shapes) {
        if (q.batched) shape.insert(shape.begin(), py::ssize_t(q.count));
        results.emplace_back(shape);
        out.push_back(results.back().mutable_data());
    }
    py::array_t<bool> flags;
    bool flag = false;
    bool* singular = nullptr;
    if (k.reports_singular && q.batched) {
        flags = py::array_t<bool>(py::ssize_t(q.count));
        singular = flags.mutable_data();
    } else if (k.reports_singular) {
        singular = &flag;
    }
    if (q.batched) {
        const py::gil_scoped_release released;
        (k.batch ? k.batch : k.evaluate)(q.data, qd.data, out.data(), singular, q.count, p);
    } else {
        k.evaluate(q.data, qd.data, out.data(), singular, 1, p);
    }
    if (results.size() == 1 && !k.reports_singular) return std::move(results[0]);
    py::tuple all(results.size() + (k.reports_singular ? 1 : 0));
    for (std::size_t i = 0; i < results.size(); ++i) all[i] = results[i];
    if (k.reports_singular) all[results.size()] = q.batched ? py::object(flags) : py::object(py::bool_(flag));
    return std::move(all);
}

// The header's descriptor of k as a dict, with what Python adds: each result's shape, the singular flag, the
// _batch function.
py::dict descriptor(const Kernel& k) {
    py::dict d;
    d["name"] = text(k.info.name);
    d["kind"] = kind_names[static_cast<int>(k.info.kind)];
    d["target"] = text(k.info.target);
    d["variant"] = text(k.info.variant);
    d["takes_velocity"] = k.info.takes_velocity;
    py::list outputs;
    for (int i = 0; i < k.info.output_count; ++i) {
        const auto& o = k.info.outputs[std::size_t(i)];
        py::tuple shape(k.shapes[std::size_t(i)].size());
        for (std::size_t j = 0; j < k.shapes[std::size_t(i)].size(); ++j) shape[j] = k.shapes[std::size_t(i)][j];
        py::dict output;
        output["name"] = text(o.name);
        output["rows"] = o.rows;
        output["cols"] = o.cols;
        output["shape"] = shape;
        outputs.append(output);
    }
    d["outputs"] = outputs;
    d["reports_singular"] = k.reports_singular;
    d["batch"] = k.batch_name ? py::object(py::str(k.batch_name)) : py::object(py::none());
    return d;
}

// Every kernel as a function of the module, and `kernels`, their descriptors in the header's order.
void bind_kernels(py::module_& m, const std::vector<Kernel>& kernels) {
    py::list descriptors;
    for (const Kernel& k : kernels) {
        const std::string name(k.info.name);
        if (k.info.takes_velocity)
            m.def(
                name.c_str(), [k](py::handle q, py::handle qd, py::handle p) { return call(k, q, qd, p); },
                py::arg("q"), py::arg("qd"), py::arg("p") = py::none(), k.doc);
        else
            m.def(
                name.c_str(), [k](py::handle q, py::handle p) { return call(k, q, py::none(), p); }, py::arg("q"),
                py::arg("p") = py::none(), k.doc);
        descriptors.append(descriptor(k));
    }
    m.attr("kernels") = descriptors;
}

// A member of Params as Python names it.
struct Parameter {
    const char* name;
    double& (*member)(Params&);
};

// Params: its attributes, a constructor taking them by name (the header's defaults for the others), and a repr
// that a Python prompt reads back. Local to the module: a Params of another chain is another type.
void bind_params(py::module_& m, const std::vector<Parameter>& parameters, const char* doc) {
    const std::string type = std::string(module_name) + ".Params";
    std::string names;
    for (const Parameter& p : parameters) names += (names.empty() ? "" : ", ") + std::string(p.name);
    py::class_<Params> c(m, "Params", py::module_local(), doc);
    c.def(py::init([parameters, names, type](const py::args& positional, const py::kwargs& values) {
        if (!positional.empty())
            throw py::type_error(type + " takes its parameters by name: " + type + "(" + names + ")");
        Params p;
        for (const auto& item : values) {
            const std::string name = py::str(item.first);
            const auto at = std::find_if(parameters.begin(), parameters.end(),
                                         [&](const Parameter& q) { return name == q.name; });
            if (at == parameters.end())
                throw py::type_error(type + " has no parameter '" + name + "'" +
                                     (names.empty() ? "" : "; it has " + names));
            try {
                at->member(p) = item.second.cast<double>();
            } catch (const py::cast_error&) {
                throw py::type_error(type + ": " + name + " must be a number, not " + type_name(item.second));
            }
        }
        return p;
    }));
    for (const Parameter& p : parameters)
        c.def_property(
            p.name, [p](Params& self) { return p.member(self); },
            [p](Params& self, double value) { p.member(self) = value; });
    c.def("__repr__", [parameters, type](Params& self) {
        std::string out = type + "(";
        for (std::size_t i = 0; i < parameters.size(); ++i)
            out += (i ? ", " : "") + std::string(parameters[i].name) + "=" +
                   std::string(py::repr(py::float_(parameters[i].member(self))));
        return out + ")";
    });
}

// A read-only copy of the header's values: no caller can change the module's constants.
template <std::size_t n>
py::array_t<double> constant(const std::array<double, n>& values) {
    py::array_t<double> a(static_cast<py::ssize_t>(n));
    std::copy(values.begin(), values.end(), a.mutable_data());
    a.attr("setflags")(py::arg("write") = false);
    return a;
}

// dof, constraint_count, joint_names, the limits and mimic_joints, from the header.
void bind_constants(py::module_& m) {
    m.attr("dof") = dof;
    m.attr("constraint_count") = constraint_count;
    py::tuple names(chain::joint_names.size());
    for (std::size_t i = 0; i < chain::joint_names.size(); ++i) names[i] = text(chain::joint_names[i]);
    m.attr("joint_names") = names;
    m.attr("lower_limits") = constant(chain::lower_limits);
    m.attr("upper_limits") = constant(chain::upper_limits);
    m.attr("velocity_limits") = constant(chain::velocity_limits);
    py::tuple mimics(chain::mimic_joints.size());
    for (std::size_t i = 0; i < chain::mimic_joints.size(); ++i) {
        py::dict mimic;
        mimic["name"] = text(chain::mimic_joints[i].name);
        mimic["master"] = chain::mimic_joints[i].master;
        mimic["multiplier"] = chain::mimic_joints[i].multiplier;
        mimic["offset"] = chain::mimic_joints[i].offset;
        mimics[i] = mimic;
    }
    m.attr("mimic_joints") = mimics;
}
)support";

// With --simd: N configurations through each kernel's detail::Batch instantiation, as its _batch function does it, but
// scattered straight into NumPy's row-major arrays.
constexpr const char* batch_support = R"support(
using Batch = chain::detail::Batch;
constexpr std::size_t lanes = Batch::size;

// Lane k of every entry of m into configuration i + k of out, row-major, for k < n: the header's scatter of m's
// transpose, whose memory order is m's row-major one.
template <class M>
void scatter_rows(const M& m, double* out, std::size_t i, std::size_t n) {
    constexpr int rows = M::RowsAtCompileTime, cols = M::ColsAtCompileTime;
    double* at = out + i * std::size_t(rows * cols);
    if constexpr (cols == 1) chain::detail::scatter(m, at, n);
    else chain::detail::scatter(Eigen::Matrix<Batch, cols, rows>(m.transpose()), at, n);
}
)support";

// What a binding adds where the header has ik_<frame> kernels: solving at one pose. It reads ik_kind, pose_argument,
// free_argument and solutions_result, which the binding defines before it.
constexpr const char* ik_support = R"support(
// An IK kernel's arguments, converted.
struct IkArguments {
    Eigen::Matrix<double, 4, 4> H;
    std::vector<double> free;  // the free joints' values, in the kernel's order
    Params p;

    // The free joints as the kernel takes them: n of them.
    template <int n>
    Eigen::Matrix<double, n, 1> free_joints() const {
        return Eigen::Map<const Eigen::Matrix<double, n, 1>>(free.data());
    }
};

// Room for every solution of a kernel that writes at most N; on the heap (the UR5's N is in the thousands), and
// left uninitialised, as the kernel writes what it returns.
template <std::size_t N>
struct IkSolutions {
    std::array<Joints, N> q;
    std::array<chain::IkFlags, N> flags;

    // The first n as Python returns them: the solutions as the rows of an (n, dof) array, their singular flags (n,).
    py::tuple results(int n) const {
        py::array_t<double> solutions({py::ssize_t(n), py::ssize_t(dof)});
        py::array_t<bool> singular(static_cast<py::ssize_t>(n));
        for (int i = 0; i < n; ++i) {
            store(q[std::size_t(i)], solutions.mutable_data(), std::size_t(i));
            singular.mutable_data()[i] = flags[std::size_t(i)].singular;
        }
        return py::make_tuple(solutions, singular);
    }

    static std::unique_ptr<IkSolutions> make() { return std::unique_ptr<IkSolutions>(new IkSolutions); }
};

// One IK kernel as Python calls it.
struct IkKernel {
    const char* name;
    const char* target;
    std::vector<const char*> free;        // the free joints' names, in the order the kernel takes their values
    int branches, max_solutions;          // the header's constants of the kernel
    std::vector<std::array<int, 2>> reads;  // the entries (row, column) of H it reads
    py::tuple (*solve)(const IkArguments& arguments);
    const char* doc;
};

// H of shape (4, 4) and the free joints of shape (free,), converted as doubles() converts q, else ValueError.
IkArguments ik_arguments(const IkKernel& k, py::handle H, py::handle free, py::handle p) {
    IkArguments a;
    a.p = params(k.name, p);
    const std::vector<py::ssize_t> pose{4, 4}, joints{py::ssize_t(k.free.size())};
    const Doubles h = doubles(k.name, pose_argument, H, "shape " + shape_text(pose));
    if (shape_of(h) != pose) throw wrong_shape(k.name, pose_argument, "shape " + shape_text(pose), h);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) a.H(r, c) = h.data()[4 * r + c];
    if (k.free.empty()) return a;
    const Doubles f = doubles(k.name, free_argument, free, "shape " + shape_text(joints));
    if (shape_of(f) != joints) throw wrong_shape(k.name, free_argument, "shape " + shape_text(joints), f);
    a.free.assign(f.data(), f.data() + k.free.size());
    return a;
}

py::dict ik_descriptor(const IkKernel& k) {
    py::dict d;
    d["name"] = text(k.name);
    d["kind"] = ik_kind;
    d["target"] = text(k.target);
    d["variant"] = "";
    d["takes_velocity"] = false;
    py::tuple free(k.free.size());
    for (std::size_t i = 0; i < k.free.size(); ++i) free[i] = text(k.free[i]);
    d["free"] = free;
    d["branches"] = k.branches;
    d["max_solutions"] = k.max_solutions;
    py::tuple reads(k.reads.size());
    for (std::size_t i = 0; i < k.reads.size(); ++i) reads[i] = py::make_tuple(k.reads[i][0], k.reads[i][1]);
    d["reads"] = reads;
    py::dict q;  // as many rows as solutions: None
    q["name"] = solutions_result;
    q["rows"] = py::none();
    q["cols"] = dof;
    q["shape"] = py::make_tuple(py::none(), dof);
    py::list outputs;
    outputs.append(q);
    d["outputs"] = outputs;
    d["reports_singular"] = true;
    d["batch"] = py::none();
    return d;
}

// Every IK kernel as a function of the module, its descriptor after bind_kernels' in `kernels`.
void bind_ik_kernels(py::module_& m, const std::vector<IkKernel>& kernels) {
    py::list descriptors = m.attr("kernels");
    for (const IkKernel& k : kernels) {
        const auto solve = [k](py::handle H, py::handle free, py::handle p) {
            return k.solve(ik_arguments(k, H, free, p));
        };
        if (k.free.empty())
            m.def(
                k.name, [solve](py::handle H, py::handle p) { return solve(H, py::none(), p); }, py::arg(pose_argument),
                py::arg("p") = py::none(), k.doc);
        else
            m.def(k.name, solve, py::arg(pose_argument), py::arg(free_argument), py::arg("p") = py::none(), k.doc);
        descriptors.append(ik_descriptor(k));
    }
}
)support";

}  // namespace

std::string python_support() { return support; }

std::string python_ik_support() { return ik_support; }

std::string python_batch_support() { return batch_support; }

}  // namespace kingen::emit
