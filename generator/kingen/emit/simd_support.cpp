#include "kingen/emit/simd_support.hpp"

namespace kingen::emit {
namespace {

constexpr const char* sincos_support = R"(
// kingen generate --simd: sin and cos by SLEEF's vector sincos (1.0 ulp), batches of configurations by xsimd.
namespace detail {

// The widest vector of doubles the target is compiled for: 8 lanes with AVX-512, 4 with AVX2, 2 with SSE2.
using Batch = xsimd::batch<double>;
inline constexpr std::size_t alignment = Batch::arch_type::alignment();

// sin and cos of every lane, by SLEEF's function for the vector width at hand (xsimd's on other targets).
inline std::pair<Batch, Batch> sincos(const Batch& x) noexcept {
#if defined(__AVX512F__)
    const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(x);
    return {Batch(r.x), Batch(r.y)};
#elif defined(__AVX2__)
    const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(x);
    return {Batch(r.x), Batch(r.y)};
#elif defined(__AVX__)
    const Sleef___m256d_2 r = Sleef_sincosd4_u10avx(x);
    return {Batch(r.x), Batch(r.y)};
#elif defined(__SSE4_1__)
    const Sleef___m128d_2 r = Sleef_sincosd2_u10sse4(x);
    return {Batch(r.x), Batch(r.y)};
#elif defined(__SSE2__)
    const Sleef___m128d_2 r = Sleef_sincosd2_u10sse2(x);
    return {Batch(r.x), Batch(r.y)};
#else
    return xsimd::sincos(x);  // a target SLEEF has no function for here
#endif
}

// sin and cos of N angles: one by one for any scalar type (float, AutoDiff) ...
template <class S, int N>
struct SinCos {
    S s[N], c[N];
    explicit SinCos(const std::array<S, N>& angle) noexcept {
        using std::cos;
        using std::sin;
        for (int i = 0; i < N; ++i) {
            s[i] = sin(angle[i]);
            c[i] = cos(angle[i]);
        }
    }
};

// ... Batch::size angles per call for double ...
template <int N>
struct SinCos<double, N> {
    static constexpr int padded = (N + int(Batch::size) - 1) / int(Batch::size) * int(Batch::size);
    alignas(alignment) double s[padded], c[padded];
    explicit SinCos(const std::array<double, N>& angle) noexcept {
        alignas(alignment) double x[padded] = {};
        for (int i = 0; i < N; ++i) x[i] = angle[i];
        for (int i = 0; i < padded; i += int(Batch::size)) {
            const std::pair<Batch, Batch> r = sincos(Batch::load_aligned(x + i));
            r.first.store_aligned(s + i);
            r.second.store_aligned(c + i);
        }
    }
};

// ... and one angle per call for a batch of configurations.
template <int N>
struct SinCos<Batch, N> {
    Batch s[N], c[N];
    explicit SinCos(const std::array<Batch, N>& angle) noexcept {
        for (int i = 0; i < N; ++i) std::tie(s[i], c[i]) = sincos(angle[i]);
    }
};
)";

constexpr const char* batch_support = R"(
// Configurations q[0], ..., q[n - 1] as one joint vector of batches; the lanes past n repeat q[n - 1].
inline Eigen::Matrix<Batch, dof, 1> gather(const Eigen::Matrix<double, dof, 1>* q, std::size_t n) noexcept {
    Eigen::Matrix<Batch, dof, 1> out;
    for (int j = 0; j < dof; ++j) {
        alignas(alignment) double lane[Batch::size];
        for (std::size_t k = 0; k < Batch::size; ++k) lane[k] = q[std::min(k, n - 1)][j];
        out[j] = Batch::load_aligned(lane);
    }
    return out;
}

// Lane k of every entry of m, in m's memory order, into out[k * R * C], ..., for k < n: into matrices m's type
// holds in double, one after the other, or into any layout that is m's memory order (a transpose's is row-major).
template <int R, int C, int Options>
void scatter(const Eigen::Matrix<Batch, R, C, Options>& m, double* out, std::size_t n) noexcept {
    constexpr int size = R * C;
    int e = 0;
#if defined(__AVX__)
    if constexpr (Batch::size == 4) {
        // Four entries of four configurations at a time, transposed in registers.
        for (; n == 4 && e + 4 <= size; e += 4) {
            const __m256d v0 = m.data()[e], v1 = m.data()[e + 1], v2 = m.data()[e + 2], v3 = m.data()[e + 3];
            const __m256d low01 = _mm256_unpacklo_pd(v0, v1), high01 = _mm256_unpackhi_pd(v0, v1);
            const __m256d low23 = _mm256_unpacklo_pd(v2, v3), high23 = _mm256_unpackhi_pd(v2, v3);
            _mm256_storeu_pd(out + e, _mm256_permute2f128_pd(low01, low23, 0x20));
            _mm256_storeu_pd(out + size + e, _mm256_permute2f128_pd(high01, high23, 0x20));
            _mm256_storeu_pd(out + 2 * size + e, _mm256_permute2f128_pd(low01, low23, 0x31));
            _mm256_storeu_pd(out + 3 * size + e, _mm256_permute2f128_pd(high01, high23, 0x31));
        }
    }
#endif
    for (; e < size; ++e) {
        alignas(alignment) double lane[Batch::size];
        m.data()[e].store_aligned(lane);
        for (std::size_t k = 0; k < n; ++k) out[k * size + e] = lane[k];
    }
}
)";

constexpr const char* instruction_set_namespace = R"(// Everything below depends on the instruction set (vector width, SLEEF function): an inline namespace per set
// keeps translation units compiled for different ones (runtime dispatch) from linking one set's code for all.
#if defined(__AVX512F__)
inline namespace avx512 {
#elif defined(__AVX2__)
inline namespace avx2 {
#elif defined(__AVX__)
inline namespace avx {
#elif defined(__SSE4_1__)
inline namespace sse4 {
#elif defined(__SSE2__)
inline namespace sse2 {
#else
inline namespace generic {
#endif
)";

}  // namespace

std::string simd_namespace_open() { return instruction_set_namespace; }

std::string simd_namespace_close() { return "}  // inline namespace (instruction set)\n"; }

std::string simd_support(bool batches) {
    return std::string(sincos_support) + (batches ? batch_support : "") + "\n}  // namespace detail\n";
}

}  // namespace kingen::emit
