// ssq-eigs: Laplacian (and mass) matrices → a few eigenpairs, §3.1–3.2.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <malloc.h>
#include <optional>

#include "cli.h"
#include "ssq/io/file.h"
#include "ssq/io/matrix_market.h"
#include "ssq/io/mesh_io.h"
#include "ssq/mesh/fingerprint.h"
#include "ssq/render/field_ply.h"
#include "ssq/spectral/eigen_file.h"
#include "ssq/spectral/eigs.h"
#include "ssq/spectral/laplacian_input.h"
#include "ssq/util/errors.h"
#include "ssq/util/log.h"

namespace {

using namespace ssq;

std::string seconds(std::chrono::steady_clock::time_point start) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return text;
}

// The %ssq metadata of an input matrix. Its file name is left out so that the
// same matrices give the same bytes whatever they are called (and through a pipe).
io::Json matrix_provenance(const io::MatrixFile& file) { return {{"metadata", file.metadata}}; }

std::string format_eigenvalue_table(const spectral::EigenFile& eigs) {
  std::string out = "# index eigenvalue residual\n";
  char line[96];
  for (Eigen::Index i = 0; i < eigs.eigenvalues.size(); ++i) {
    std::snprintf(line, sizeof line, "%lld %.17g %.3g\n", static_cast<long long>(i), eigs.eigenvalues(i),
                  eigs.residuals(i));
    out += line;
  }
  return out;
}

// The mesh for --export-ply, checked against the Laplacian before any solving.
mesh::TriMesh load_export_mesh(const std::string& mesh_path, const std::string& fingerprint, int n,
                               const std::string& l_name) {
  mesh::PreparePolicy policy;  // the fingerprint check below is what ties the mesh to the matrix
  policy.allow_boundary = true;
  policy.allow_components = true;
  mesh::TriMesh mesh = io::load_mesh(mesh_path, policy);
  if (fingerprint.empty())
    throw InputError(l_name + ": has no %ssq fingerprint= line, so it cannot be checked against " +
                     io::display_name(mesh_path) + " for --export-ply");
  mesh::require_same_mesh(mesh::fingerprint(mesh), fingerprint, l_name);
  if (mesh.num_vertices() != n)
    throw InputError(io::display_name(mesh_path) + ": has " + std::to_string(mesh.num_vertices()) + " vertices but " +
                     l_name + " has " + std::to_string(n) + " rows");
  return mesh;
}

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the heap instead of returning it to the kernel:
  // the solver allocates and frees many blocks of n doubles, and each page
  // handed back and taken again costs a page fault (a sixth of the run at 50k
  // vertices on a virtual machine).
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  std::string laplacian_path = "-", mass_path, output = "-", factorization = "auto", export_mesh;
  std::vector<std::string> export_ply;
  int k = 0, ncv = 0, max_iterations = 1000;
  std::optional<double> sigma;
  double tolerance = 1e-10;
  bool binary = false, table = false;
  std::string verify = "auto";

  auto app = cli::make_app("ssq-eigs", "A few eigenpairs of a mesh Laplacian (ARPACK shift-invert)");
  app->add_option("laplacian", laplacian_path,
                  "Stiffness matrix L (Matrix Market, from ssq-laplace), or an eigen file with --export-ply; - for stdin")
      ->capture_default_str();
  app->add_option("--mass", mass_path, "Mass matrix M: solve L e = λ M e (without: L e = λ e)");
  app->add_option("-k,--count", k, "Number of eigenpairs (required with a matrix)")->check(CLI::PositiveNumber);
  app->add_option("--sigma", sigma, "Return the K eigenvalues nearest this value (default: the K smallest)");
  cli::output(app->add_option("-o,--output", output, "Eigen file; - for stdout (binary when the name ends in .bin)"))
      ->capture_default_str();
  app->add_flag("--binary", binary, "Write the binary eigen file (JSON header line + float64 block) whatever the name");
  app->add_flag("--table", table, "Write a text table 'index eigenvalue residual' instead of the eigen file");
  app->add_option("--ncv", ncv, "Lanczos basis size [default: max(2K+1, 20)]")->check(CLI::PositiveNumber);
  app->add_option("--tolerance", tolerance, "ARPACK relative tolerance of the Ritz values (0 = machine precision)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app->add_option("--max-iterations", max_iterations, "ARPACK restarts before giving up")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app->add_option("--factorization", factorization,
                  "L - σM factorization: auto (CHOLMOD LDL^T, UMFPACK LU if unstable), ldlt, cholesky, lu")
      ->check(CLI::IsMember({"auto", "ldlt", "cholesky", "lu"}))
      ->capture_default_str();
  app->add_option("--verify", verify,
                  "Count eigenvalues by Sylvester inertia to catch missed copies of repeated ones: auto (when "
                  "repeated eigenvalues are found), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  app->add_option("--export-ply", export_ply, "Also write eigenvector I (0-based) on the mesh as a coloured PLY")
      ->expected(2)
      ->type_name("I OUT.ply");
  app->add_option("--mesh", export_mesh, "The mesh the Laplacian was built from (for --export-ply)");

  return cli::run(*app, argc, argv, [&] {
    if (!export_ply.empty() && export_mesh.empty()) throw UsageError("--export-ply needs --mesh MESH");
    if (export_ply.empty() && !export_mesh.empty()) throw UsageError("--mesh is only used with --export-ply");
    int export_index = -1;
    if (!export_ply.empty()) {
      try {
        std::size_t used = 0;
        export_index = std::stoi(export_ply[0], &used);
        if (used != export_ply[0].size() || export_index < 0) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw UsageError("--export-ply: eigenvector index '" + export_ply[0] + "' is not a non-negative integer");
      }
    }
    if (laplacian_path == "-" && mass_path == "-") throw UsageError("L and --mass cannot both be stdin");
    const std::string l_name = io::display_name(laplacian_path);
    const std::string input = io::read_file(laplacian_path);

    // An eigen file as input: only export one of its eigenvectors.
    const std::size_t first = input.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && input[first] == '{') {
      if (export_index < 0) throw UsageError(l_name + " is an eigen file: give --export-ply I OUT.ply --mesh MESH");
      if (k || sigma || !mass_path.empty() || table || binary)
        throw UsageError(l_name + " is an eigen file: -k, --sigma, --mass, --table and --binary do not apply");
      const auto start = std::chrono::steady_clock::now();
      const spectral::EigenFile eigs = spectral::parse_eigen_file(input, l_name);
      log::info("parsed " + l_name + " (" + std::to_string(input.size()) + " bytes) in " +
                seconds(start) + " s");
      const mesh::TriMesh mesh = load_export_mesh(export_mesh, eigs.mesh_fingerprint, static_cast<int>(eigs.vectors.rows()), l_name);
      const std::string ply =
          render::format_field_ply(mesh, spectral::eigenvector(eigs, export_index, eigs.mesh_fingerprint, l_name));
      io::write_file_atomically(export_ply[1], ply);
      return;
    }
    if (k == 0) throw UsageError("-k K is required");
    if (export_index >= k)
      throw UsageError("--export-ply " + export_ply[0] + ": only eigenvectors 0.." + std::to_string(k - 1) +
                       " are computed");
    if (sigma && !std::isfinite(*sigma)) throw UsageError("--sigma must be finite");
    if (output != "-" && (output == laplacian_path || output == mass_path))
      throw UsageError("-o " + output + " would overwrite an input");

    std::optional<std::string> mass_bytes;
    const std::string m_name = mass_path.empty() ? "" : io::display_name(mass_path);
    if (!mass_path.empty()) mass_bytes = io::read_file(mass_path);
    const spectral::LaplacianInput matrices = spectral::parse_laplacian_input(input, l_name, mass_bytes, m_name);
    const io::MatrixFile& stiffness = matrices.stiffness;
    const std::optional<io::MatrixFile>& mass = matrices.mass;
    const int n = static_cast<int>(stiffness.matrix.rows());
    const std::string& fingerprint = matrices.fingerprint;
    std::optional<mesh::TriMesh> mesh;
    if (export_index >= 0) mesh = load_export_mesh(export_mesh, fingerprint, n, l_name);
    if (k >= n)
      throw InputError(l_name + ": has " + std::to_string(n) + " rows, so at most " + std::to_string(n - 1) +
                       " eigenpairs can be computed, not -k " + std::to_string(k));
    if (ncv && (ncv <= k || ncv > n))
      throw UsageError("--ncv " + std::to_string(ncv) + " must be in [K + 1, n] = [" + std::to_string(k + 1) + ", " +
                       std::to_string(n) + "]");

    spectral::EigsOptions options;
    options.k = k;
    options.sigma = sigma;
    options.ncv = ncv;
    options.tolerance = tolerance;
    options.max_iterations = max_iterations;
    options.verify = verify == "always"  ? spectral::Verification::Always
                     : verify == "never" ? spectral::Verification::Never
                                         : spectral::Verification::Auto;
    options.factorization = factorization == "ldlt"       ? spectral::Factorization::Ldlt
                            : factorization == "cholesky" ? spectral::Factorization::Cholesky
                            : factorization == "lu"     ? spectral::Factorization::LU
                                                        : spectral::Factorization::Auto;
    spectral::EigsResult result =
        spectral::solve_eigenpairs(stiffness.matrix, mass ? &mass->matrix : nullptr, options);

    spectral::EigenFile eigs;
    eigs.mesh_fingerprint = fingerprint;
    eigs.problem = mass ? "generalized" : "standard";
    eigs.which = sigma ? "nearest" : "smallest";
    eigs.sigma = result.shift;
    eigs.eigenvalues = result.eigenvalues;
    eigs.vectors = std::move(result.vectors);
    eigs.residuals = result.residuals;
    io::Json parameters = {{"k", k},
                           {"sigma", sigma ? io::Json(*sigma) : io::Json(nullptr)},
                           {"mass", !mass_path.empty()},
                           {"ncv", result.ncv},
                           {"tolerance", tolerance},
                           {"max_iterations", max_iterations},
                           {"factorization", factorization},
                           {"verify", verify}};
    eigs.generator = io::document_header("eigs", 1, "ssq-eigs", parameters)["generator"];
    eigs.solver = {{"method", "arpack-ng dsaupd/dseupd, shift-invert (mode 3)"},
                   {"factorization", result.factorization},
                   {"ncv", result.ncv},
                   {"tolerance", tolerance},
                   {"iterations", result.iterations},
                   {"operator_applications", result.operator_applications},
                   {"converged", result.converged},
                   {"eigenvalues_below_sigma", result.eigenvalues_below_shift >= 0
                                                   ? io::Json(result.eigenvalues_below_shift)
                                                   : io::Json(nullptr)}};
    eigs.laplacian = {{"stiffness", matrix_provenance(stiffness)},
                      {"mass", mass ? matrix_provenance(*mass) : io::Json(nullptr)}};

    char summary[400];
    std::snprintf(summary, sizeof summary,
                  "%d eigenpairs of %d x %d (%s), lambda in [%.6g, %.6g], largest residual %.2g; %s %.2f s, "
                  "%d solves in %.2f s, count check %.2f s",
                  k, n, n, eigs.problem.c_str(), result.eigenvalues(0), result.eigenvalues(k - 1),
                  result.residuals.maxCoeff(), result.factorization.c_str(), result.factorization_seconds,
                  result.operator_applications, result.iteration_seconds, result.verification_seconds);
    log::info(summary);

    // Everything is computed before anything is written: a failure leaves no file.
    const auto format_start = std::chrono::steady_clock::now();
    const bool binary_name = output.size() >= 4 && output.compare(output.size() - 4, 4, ".bin") == 0;
    const std::string payload =
        table ? format_eigenvalue_table(eigs) : spectral::format_eigen_file(eigs, binary || binary_name);
    const std::string format_seconds = seconds(format_start);
    const std::string ply =
        mesh ? render::format_field_ply(*mesh, spectral::eigenvector(eigs, export_index, fingerprint, l_name)) : "";
    const auto start = std::chrono::steady_clock::now();
    io::write_file_atomically(output, payload);
    log::info("wrote " + io::display_name(output, true) + " (" + std::to_string(payload.size()) + " bytes): formatted in " +
              format_seconds + " s, written in " + seconds(start) + " s");
    if (mesh) io::write_file_atomically(export_ply[1], ply);
  });
}
