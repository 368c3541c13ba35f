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
  std::string s = "#!/bin/bash\n";
  s += "# mjrescue sweep: " + std::to_string(job_count) +
       " jobs as a Slurm array, one task a job (docs/sweeps.md).\n";
  s += "# Submit: sbatch " + ShellQuote((dir / "sweep.sbatch").string()) + "\n";
  s += "# Then:   mjrescue sweep collect " + ShellQuote(dir.string()) + "\n";
  s += "#SBATCH --job-name=" + job_name + "\n";
  s += "#SBATCH --array=0-" + std::to_string(job_count - 1) + "\n";
  s += "#SBATCH --output=" + output + "\n";
  s += "export EGL_PLATFORM=surfaceless\n";
  s += "exec " + TaskCommand(ShellQuote(exe.string()), sweep_file, dir, "SLURM_ARRAY_TASK_ID");
  return s + "\n";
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
  YAML::Node container;
  container["name"] = "sweep";
  container["image"] = o.image;
  container["workingDir"] = o.mount;
  for (const std::string& part : {std::string("sh"), std::string("-c"), script})
    container["command"].push_back(part);
  container["command"].SetStyle(YAML::EmitterStyle::Flow);
  YAML::Node env;
  env["name"] = "EGL_PLATFORM";
  env["value"] = "surfaceless";
  env.SetStyle(YAML::EmitterStyle::Flow);
  container["env"].push_back(env);
  YAML::Node mount;
  mount["name"] = "data";
  mount["mountPath"] = o.mount;
  mount.SetStyle(YAML::EmitterStyle::Flow);
  container["volumeMounts"].push_back(mount);

  YAML::Node pod;
  pod["restartPolicy"] = "Never";
  pod["containers"].push_back(container);
  YAML::Node volume;
  volume["name"] = "data";
  volume["persistentVolumeClaim"]["claimName"] = o.pvc;
  pod["volumes"].push_back(volume);

  YAML::Node job;
  job["apiVersion"] = "batch/v1";
  job["kind"] = "Job";
  job["metadata"]["name"] = o.name;
  job["metadata"]["labels"]["app"] = "mjrescue-sweep";
  job["spec"]["completionMode"] = "Indexed";
  job["spec"]["completions"] = o.completions;
  job["spec"]["parallelism"] = o.parallelism;
  job["spec"]["backoffLimit"] = o.backoff_limit;
  job["spec"]["template"]["metadata"]["labels"]["app"] = "mjrescue-sweep";
  job["spec"]["template"]["spec"] = pod;
  YAML::Emitter y;
  y << job;
  if (!y.good()) throw SweepError(std::string("the Kubernetes Job: ") + y.GetLastError());
  return "# mjrescue sweep: " + std::to_string(o.completions) +
         " jobs as a Kubernetes Indexed Job (docs/sweeps.md). Submit: kubectl apply -f this "
         "file.\n# Then: mjrescue sweep collect " +
         ShellQuote(o.dir.lexically_normal().string()) + " (in the shared folder; " + dir +
         " in the pods)\n" + y.c_str() + "\n";
}

}  // namespace mjr::run
