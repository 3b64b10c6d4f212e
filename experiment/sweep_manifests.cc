#include "experiment/sweep_manifests.h"

#include <filesystem>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/string_view.h"
#include "common/file_util.h"
#include "common/json.h"
#include "common/status_macros.h"
#include "sweepdir/sweep_directory.h"

namespace ponder {
namespace {

// The image as deploy/kustomization.yaml names it; `kustomize edit set
// image ponder=REGISTRY/ponder:TAG` in each directory points it elsewhere.
constexpr char kKustomizationHead[] =
    "apiVersion: kustomize.config.k8s.io/v1beta1\n"
    "kind: Kustomization\n"
    "images:\n"
    "  - name: ponder\n"
    "    newName: ponder\n"
    "    newTag: 0.1.0\n";

constexpr char kPodSecurity[] =
    "      securityContext:\n"
    "        runAsNonRoot: true\n"
    "        runAsUser: 10001\n"
    "        runAsGroup: 10001\n"
    "        fsGroup: 10001\n";

// A YAML flow list of quoted strings (JSON's quoting is YAML's).
std::string YamlList(const std::vector<std::string>& items) {
  std::vector<std::string> quoted;
  for (const std::string& item : items) quoted.push_back(DumpJson(Json(item)));
  return absl::StrCat("[", absl::StrJoin(quoted, ", "), "]");
}

std::string Labels(absl::string_view component) {
  return absl::StrCat("{app.kubernetes.io/name: ponder, ",
                      "app.kubernetes.io/component: ", component, "}");
}

// A container's end: no privilege escalation, the claim at `sweep_dir`.
std::string ContainerTail(const std::string& sweep_dir) {
  return absl::StrCat(
      "          securityContext:\n"
      "            allowPrivilegeEscalation: false\n"
      "          volumeMounts:\n"
      "            - {name: sweep, mountPath: ",
      DumpJson(Json(sweep_dir)), "}\n");
}

// The pod's last container's end and the pod's volumes.
std::string LastContainerTail(const std::string& sweep_dir) {
  return absl::StrCat(ContainerTail(sweep_dir),
                      "      volumes:\n"
                      "        - name: sweep\n"
                      "          persistentVolumeClaim: {claimName: sweep}\n");
}

// A Kubernetes object's first lines: its API, kind, name and labels (the
// component label is the name).
std::string ObjectHeader(absl::string_view api_version, absl::string_view kind,
                         absl::string_view name) {
  return absl::StrCat("apiVersion: ", api_version, "\nkind: ", kind,
                      "\nmetadata:\n  name: ", name,
                      "\n  labels: ", Labels(name), "\n");
}

std::string SweepJobYaml(const SweepManifestOptions& options) {
  const size_t runs = options.spec.Runs().size();
  std::string args;
  for (const std::string& arg : IndexRunArgs(options.spec, options.sweep_dir)) {
    absl::StrAppend(&args, "            - ", DumpJson(Json(arg)), "\n");
  }
  return absl::StrCat(
      "# Written by `ponder sweep --emit=k8s`: the sweep of ", kSweepConfigFile,
      ", one\n"
      "# pod per run (deploy/README.md, \"A sweep over Kubernetes\").\n"
      "# Every pod mounts the claim at the sweep directory, so it must be\n"
      "# ReadWriteMany (NFS, CephFS, a cloud file store).\n",
      ObjectHeader("v1", "PersistentVolumeClaim", "sweep"),
      "spec:\n"
      "  accessModes: [ReadWriteMany]\n"
      "  resources:\n"
      "    requests:\n"
      "      storage: 10Gi\n"
      "---\n",
      ObjectHeader("batch/v1", "Job", "sweep"),
      "spec:\n"
      "  # Index I runs run I of the grid order (ponder sweep --help).\n"
      "  completionMode: Indexed\n"
      "  completions: ",
      runs, "\n  parallelism: ", options.parallelism,
      "\n"
      "  # A pod that failed (a crash, a lost node) is started again and\n"
      "  # redoes its run from the start; about one retry per run in all.\n"
      "  backoffLimit: ",
      runs,
      "\n"
      "  template:\n"
      "    metadata:\n"
      "      labels: ",
      Labels("sweep"),
      "\n"
      "    spec:\n"
      "      restartPolicy: OnFailure\n"
      "      # SIGTERM: the run stops cleanly; its retry redoes it.\n"
      "      terminationGracePeriodSeconds: 60\n",
      kPodSecurity,
      "      containers:\n"
      "        - name: run\n"
      "          image: ponder\n"
      "          args:\n",
      args,
      "          env:\n"
      "            - name: JOB_COMPLETION_INDEX\n"
      "              valueFrom:\n"
      "                fieldRef:\n"
      "                  fieldPath: metadata.annotations['batch.kubernetes.io/"
      "job-completion-index']\n"
      "          resources:\n",
      absl::StrFormat("            requests: {cpu: \"%d\", memory: 1Gi}\n"
                      "            limits: {cpu: \"%d\", memory: 2Gi}\n",
                      options.cpus_per_run, options.cpus_per_run),
      LastContainerTail(options.sweep_dir));
}

std::string AggregateJobYaml(const SweepManifestOptions& options) {
  return absl::StrCat(
      "# Written by `ponder sweep --emit=k8s`: once the Job `sweep` is\n"
      "# complete, ",
      kResultsFile, " and ", kSweepCsvFile,
      " of its runs on the claim `sweep`;\n"
      "# the pod stays up for `kubectl cp` (deploy/README.md).\n",
      ObjectHeader("batch/v1", "Job", "sweep-aggregate"),
      "spec:\n"
      "  parallelism: 1\n"
      "  completions: 1\n"
      "  # It names the runs that are missing and fails: not worth retrying.\n"
      "  backoffLimit: 0\n"
      "  template:\n"
      "    metadata:\n"
      "      labels: ",
      Labels("sweep-aggregate"),
      "\n"
      "    spec:\n"
      "      restartPolicy: Never\n"
      "      terminationGracePeriodSeconds: 10\n",
      kPodSecurity,
      "      containers:\n"
      "        - name: aggregate\n"
      "          image: ponder\n"
      "          # The image has no matplotlib: `ponder plot` the copy.\n"
      "          args: ",
      YamlList({"sweep", "--aggregate=" + options.sweep_dir, "--noplot"}),
      "\n"
      "          resources:\n"
      "            requests: {cpu: 100m, memory: 256Mi}\n"
      "            limits: {cpu: \"1\", memory: 1Gi}\n",
      ContainerTail(options.sweep_dir),
      "        # Keeps the pod, and so the sweep directory, reachable by\n"
      "        # `kubectl cp` after the aggregation.\n"
      "        - name: results\n"
      "          image: ponder\n"
      "          command: [sh, -c, 'trap \"exit 0\" TERM; sleep infinity & "
      "wait']\n"
      "          resources:\n"
      "            requests: {cpu: 10m, memory: 16Mi}\n"
      "            limits: {cpu: 100m, memory: 64Mi}\n",
      LastContainerTail(options.sweep_dir));
}

}  // namespace

std::vector<std::string> IndexRunArgs(const SweepConfig& spec,
                                      const std::string& sweep_dir) {
  std::vector<std::string> args = {"sweep", "--only_index=env",
                                   "--out=" + sweep_dir, "--noplot"};
  for (std::string& arg : spec.GridArgs()) args.push_back(std::move(arg));
  for (std::string& arg : spec.SettingArgs()) args.push_back(std::move(arg));
  return args;
}

absl::Status WriteSweepManifests(const std::string& dir,
                                 const SweepManifestOptions& options) {
  const SweepDirectory sweep(dir);
  std::error_code error;
  std::filesystem::create_directories(sweep.aggregate(), error);
  if (error) {
    return absl::InternalError(absl::StrCat("cannot create ", sweep.aggregate(),
                                            ": ", error.message()));
  }
  const char* run_note =
      "# `kubectl apply -k DIR`: the sweep's runs, one pod each "
      "(deploy/README.md).\n";
  const char* aggregate_note =
      "# `kubectl apply -k DIR/aggregate` once the Job `sweep` is complete "
      "(deploy/README.md).\n";
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(
      sweep.kustomization(),
      absl::StrCat(run_note, kKustomizationHead, "resources:\n  - ",
                   kSweepJobFile, "\n")));
  PONDER_RETURN_IF_ERROR(
      WriteFileAtomically(sweep.sweep_job(), SweepJobYaml(options)));
  PONDER_RETURN_IF_ERROR(WriteFileAtomically(
      sweep.aggregate_kustomization(),
      absl::StrCat(aggregate_note, kKustomizationHead, "resources:\n  - ",
                   kAggregateJobFile, "\n")));
  return WriteFileAtomically(sweep.aggregate_job(), AggregateJobYaml(options));
}

}  // namespace ponder
