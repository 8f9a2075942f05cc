// tsunagi: mpirun -n N tsunagi SCENE.yaml [--output DIR] [--set key=value ...] [--check]
//          [--restart latest|FILE] [--branch FILE] [--version] [--help] [PETSc options]
#include <mpi.h>
#include <petscsys.h>

#include "tsunagi/petsc_compat.hpp"

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "tsunagi/config.hpp"
#include "tsunagi/exit_codes.hpp"
#include "tsunagi/particle_io.hpp"
#include "tsunagi/scene.hpp"
#include "tsunagi/simulation.hpp"

#ifndef TSUNAGI_VERSION
#define TSUNAGI_VERSION "unknown"
#endif

namespace {

const char* kUsage =
    "usage: mpirun -n N tsunagi SCENE.yaml [options] [PETSc options]\n"
    "\n"
    "options:\n"
    "  --output DIR         write results to DIR (default: the scene's output.directory)\n"
    "  --set KEY=VALUE      override a scene value; list items by index (bodies.0.density=400);\n"
    "                       may be repeated\n"
    "  --check              validate the scene, build the particles, print counts per kind and\n"
    "                       per rank and a memory estimate, and exit without stepping\n"
    "  --restart latest|FILE  continue from the newest complete checkpoint in the output\n"
    "                       directory, or from FILE\n"
    "  --branch FILE        start from FILE, a checkpoint of a run of this scene with bodies (the\n"
    "                       scene given has none): their particles are dropped and the run goes on\n"
    "                       in --output, which starts with the parent's CSV rows up to FILE's time\n"
    "  --version            print the version and exit\n"
    "  --help               print this help and exit\n"
    "\n"
    "Every argument starting with a single '-' goes to PETSc (e.g. -ppe_ksp_monitor, -log_view,\n"
    "-ppe_ksp_rtol 1e-10); the command line wins over the scene's petsc: block.\n"
    "\n"
    "exit codes: 0 success, 2 usage error, 3 bad scene, 4 I/O error, 5 numerical breakdown,\n"
    "            6 interrupted by SIGTERM/SIGUSR1/Ctrl-C (checkpoint written; rerun with --restart latest),\n"
    "            70 internal error\n";

struct Args {
  std::string scene, output, restart, branch, error;
  std::vector<std::string> overrides;
  bool check = false, version = false, help = false;
  std::vector<char*> petsc;  // argv for PetscInitialize
};

Args parseArgs(int argc, char** argv) {
  Args a;
  a.petsc.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&](const char* opt) -> std::string {
      if (i + 1 >= argc) { if (a.error.empty()) a.error = std::string(opt) + " needs a value"; return {}; }
      return argv[++i];
    };
    if (s == "--output") a.output = value("--output");
    else if (s == "--set") {
      const std::string kv = value("--set");
      if (!kv.empty() && kv.find('=') == std::string::npos && a.error.empty())
        a.error = "--set takes KEY=VALUE, got '" + kv + "'";
      if (!kv.empty()) a.overrides.push_back(kv);
    } else if (s.rfind("--set=", 0) == 0) a.overrides.push_back(s.substr(6));
    else if (s.rfind("--output=", 0) == 0) a.output = s.substr(9);
    else if (s == "--restart") a.restart = value("--restart");
    else if (s.rfind("--restart=", 0) == 0) a.restart = s.substr(10);
    else if (s == "--branch") a.branch = value("--branch");
    else if (s.rfind("--branch=", 0) == 0) a.branch = s.substr(9);
    else if (s == "--check") a.check = true;
    else if (s == "--version") a.version = true;
    else if (s == "--help" || s == "-h") a.help = true;
    else if (s.rfind("--", 0) == 0) { if (a.error.empty()) a.error = "unknown option '" + s + "' (see --help)"; }
    else if (s.size() > 1 && s[0] == '-') {
      // A PETSc option, with its value if the next argument is not an option itself.
      a.petsc.push_back(argv[i]);
      if (i + 1 < argc && argv[i + 1][0] != '-') a.petsc.push_back(argv[++i]);
      else if (i + 1 < argc && argv[i + 1][0] == '-' && std::strlen(argv[i + 1]) > 1 &&
               (std::isdigit(static_cast<unsigned char>(argv[i + 1][1])) || argv[i + 1][1] == '.'))
        a.petsc.push_back(argv[++i]);  // a negative number
    } else if (a.scene.empty()) a.scene = s;
    else if (a.error.empty()) a.error = "unexpected argument '" + s + "': give one scene file (see --help)";
  }
  if (!a.help && !a.version && a.scene.empty() && a.error.empty()) a.error = "no scene file given (see --help)";
  if (!a.restart.empty() && !a.branch.empty() && a.error.empty())
    a.error = "--restart continues a run in its own directory, --branch starts a new one: give one of them";
  a.petsc.push_back(nullptr);
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tsunagi;
  Args args = parseArgs(argc, argv);
  int pargc = static_cast<int>(args.petsc.size()) - 1;
  char** pargv = args.petsc.data();
  if (PetscInitialize(&pargc, &pargv, nullptr, nullptr) != PETSC_SUCCESS) {
    std::cerr << "tsunagi: error: PETSc/MPI initialisation failed\n";
    return kExitInternal;
  }
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  // PETSc errors come back as codes; tsunagi turns them into one clear message.
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int code = kExitSuccess;
  if (args.help || args.version) {
    if (rank == 0) std::cout << (args.help ? kUsage : "tsunagi " TSUNAGI_VERSION "\n");
  } else if (!args.error.empty()) {
    if (rank == 0) std::cerr << "tsunagi: error: " << args.error << "\n";
    code = kExitUsage;
  } else {
    try {
      // Every rank parses the same file: a scene error is collective, printed once.
      SceneSpec scene = loadScene(args.scene, args.overrides);
      for (const auto& [key, value] : scene.petscOptions) {
        const std::string name = "-" + key;
        PetscBool set = PETSC_FALSE;
        if (PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set) != PETSC_SUCCESS) throw std::runtime_error("PetscOptionsHasName failed");
        if (!set && PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str()) != PETSC_SUCCESS)
          throw SceneError(args.scene + ": petsc." + key + ": PETSc rejected the option");
      }
      installSignalHandlers();
      RunOptions opts;
      opts.outputDirectory = args.output;
      opts.restart = args.restart;
      opts.branch = args.branch;
      opts.checkOnly = args.check;
      for (int i = 0; i < argc; ++i) opts.commandLine.emplace_back(argv[i]);
      Simulation sim(MPI_COMM_WORLD, std::move(scene), opts);
      code = sim.run();
    } catch (const SceneError& e) {
      if (rank == 0) std::cerr << "tsunagi: error: " << e.what() << "\n";
      code = kExitBadScene;
    } catch (const IoError& e) {
      if (rank == 0) std::cerr << "tsunagi: error: " << e.what() << "\n";
      code = kExitIo;
    } catch (const std::exception& e) {
      // Not agreed across ranks: report where it happened and take every rank down.
      std::cerr << "tsunagi: internal error on rank " << rank << ": " << e.what() << "\n" << std::flush;
      MPI_Abort(MPI_COMM_WORLD, kExitInternal);
    }
  }
  PetscFinalize();
  return code;
}
