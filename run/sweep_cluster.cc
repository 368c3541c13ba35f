// Cluster job files of a sweep (run/sweep.h): a Slurm array script and a Kubernetes
// Indexed Job, each task running one job as a local worker does.

#include <yaml-cpp/yaml.h>

#include <cctype>

#include "common/shell_quote.h"
#include "run/sweep.h"

namespace mjr::run {
namespace {

namespace fs = std::filesystem;

// What a task runs: `<exe> sweep <sweep> --out <dir> --job-index "$<index_variable>" --quiet`.
std::string TaskCommand(const std::string& exe, const fs::path& sweep_file, const fs::path& dir,
                        const std::string& index_variable) {
  return exe + " sweep " + ShellQuote(sweep_file.string()) + " --out " + ShellQuote(dir.string()) +
         " --job-index \"$" + index_variable + "\" --quiet";
}

// `p`, relative to the shared folder, inside the container's mount.
std::string InMount(const fs::path& p, const std::string& mount, const char* what) {
  const fs::path n = p.lexically_normal();
  if (p.is_absolute() || n.empty() || *n.begin() == "..") {
    throw SweepError(std::string(what) + " '" + p.string() +
                     "': give it relative to the shared folder's root (the folder mounted at " +
                     mount + "), and inside it");
  }
  return (fs::path(mount) / n).string();
}

}  // namespace

std::string SlurmScript(const std::string& job_name, size_t job_count, const fs::path& exe,
                        const fs::path& sweep_file, const fs::path& dir) {
  const std::string output = (dir / "jobs" / "slurm-%A_%a.out").string();
  if (output.find_first_of(" \t\n'\"") != std::string::npos) {
    throw SweepError("--out '" + dir.string() +
                     "': Slurm's #SBATCH --output line cannot hold spaces or quotes");
  }
  return "#!/bin/bash\n"
         "# mjrescue sweep: " + std::to_string(job_count) + " jobs as a Slurm array, one task a "
         "job (docs/sweeps.md).\n"
         "# Submit: sbatch " + ShellQuote((dir / "sweep.sbatch").string()) + "\n"
         "# Then:   mjrescue sweep collect " + ShellQuote(dir.string()) + "\n"
         "#SBATCH --job-name=" + job_name + "\n"
         "#SBATCH --array=0-" + std::to_string(job_count - 1) + "\n"
         "#SBATCH --output=" + output + "\n"
         "export EGL_PLATFORM=surfaceless\n"
         "exec " + TaskCommand(ShellQuote(exe.string()), sweep_file, dir, "SLURM_ARRAY_TASK_ID") +
         "\n";
}

std::string KubernetesName(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool ok = (l >= 'a' && l <= 'z') || (l >= '0' && l <= '9');
    if (ok) {
      out += l;
    } else if (!out.empty() && out.back() != '-') {
      out += '-';
    }
  }
  if (out.size() > 63) out.resize(63);
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "mjrescue-sweep" : out;
}

std::string KubernetesJob(const KubernetesJobOptions& o) {
  const std::string sweep = InMount(o.sweep_file, o.mount, "the sweep file");
  const std::string dir = InMount(o.dir, o.mount, "--out");
  // Exits 1 and 3 are finished jobs (result.json says how): completions, not failures, so
  // that the Job retries crashed pods only.
  const std::string script = TaskCommand("mjrescue", sweep, dir, "JOB_COMPLETION_INDEX") +
                             "; rc=$?; if [ \"$rc\" -eq 1 ] || [ \"$rc\" -eq 3 ]; then exit 0; "
                             "fi; exit \"$rc\"";
  YAML::Emitter y;
  y << YAML::BeginMap;
  y << YAML::Key << "apiVersion" << YAML::Value << "batch/v1";
  y << YAML::Key << "kind" << YAML::Value << "Job";
  y << YAML::Key << "metadata" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << o.name;
  y << YAML::Key << "labels" << YAML::Value << YAML::BeginMap << YAML::Key << "app"
    << YAML::Value << "mjrescue-sweep" << YAML::EndMap;
  y << YAML::EndMap;
  y << YAML::Key << "spec" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "completionMode" << YAML::Value << "Indexed";
  y << YAML::Key << "completions" << YAML::Value << o.completions;
  y << YAML::Key << "parallelism" << YAML::Value << o.parallelism;
  y << YAML::Key << "backoffLimit" << YAML::Value << o.backoff_limit;
  y << YAML::Key << "template" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "metadata" << YAML::Value << YAML::BeginMap << YAML::Key << "labels"
    << YAML::Value << YAML::BeginMap << YAML::Key << "app" << YAML::Value << "mjrescue-sweep"
    << YAML::EndMap << YAML::EndMap;
  y << YAML::Key << "spec" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "restartPolicy" << YAML::Value << "Never";
  y << YAML::Key << "containers" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << "sweep";
  y << YAML::Key << "image" << YAML::Value << o.image;
  y << YAML::Key << "workingDir" << YAML::Value << o.mount;
  y << YAML::Key << "command" << YAML::Value << YAML::Flow << YAML::BeginSeq << "sh" << "-c"
    << YAML::DoubleQuoted << script << YAML::EndSeq;
  y << YAML::Key << "env" << YAML::Value << YAML::BeginSeq << YAML::Flow << YAML::BeginMap
    << YAML::Key << "name" << YAML::Value << "EGL_PLATFORM" << YAML::Key << "value"
    << YAML::Value << "surfaceless" << YAML::EndMap << YAML::EndSeq;
  y << YAML::Key << "volumeMounts" << YAML::Value << YAML::BeginSeq << YAML::Flow
    << YAML::BeginMap << YAML::Key << "name" << YAML::Value << "data" << YAML::Key
    << "mountPath" << YAML::Value << o.mount << YAML::EndMap << YAML::EndSeq;
  y << YAML::EndMap << YAML::EndSeq;  // the container, the containers
  y << YAML::Key << "volumes" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  y << YAML::Key << "name" << YAML::Value << "data";
  y << YAML::Key << "persistentVolumeClaim" << YAML::Value << YAML::BeginMap << YAML::Key
    << "claimName" << YAML::Value << o.pvc << YAML::EndMap;
  y << YAML::EndMap << YAML::EndSeq;  // the volume, the volumes
  y << YAML::EndMap << YAML::EndMap << YAML::EndMap << YAML::EndMap;  // pod spec .. document
  if (!y.good()) throw SweepError(std::string("the Kubernetes Job: ") + y.GetLastError());
  return "# mjrescue sweep: " + std::to_string(o.completions) +
         " jobs as a Kubernetes Indexed Job (docs/sweeps.md).\n# kubectl apply -f sweep-job.yaml; "
         "when it completes: mjrescue sweep collect " + dir + "\n" + y.c_str() + "\n";
}

}  // namespace mjr::run
