# `kubectl apply -k deploy/` runs one experiment (see deploy/README.md).
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
resources:
  - learner.yaml
  - actors.yaml

# The image every container runs; point it at your registry here (or with
# `kustomize edit set image ponder=REGISTRY/ponder:TAG`).
images:
  - name: ponder
    newName: ponder
    newTag: 0.1.0

# The number of actors: the one place to set it.
replicas:
  - name: actors
    count: 2

# The experiment's settings, shared by the learner and every actor.
configMapGenerator:
  - name: experiment
    files:
      - experiment.flags

# The learner waits for as many actors as the Deployment runs.
replacements:
  - source: {kind: Deployment, name: actors, fieldPath: spec.replicas}
    targets:
      - select: {kind: Job, name: learner}
        fieldPaths: ["spec.template.spec.containers.[name=learner].args.1"]
        options: {delimiter: "=", index: 1}
