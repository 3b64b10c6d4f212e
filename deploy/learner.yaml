# The learner: one pod (a Job, so a learner that finished is not started
# again; one that crashed or was preempted restarts with --resume and goes
# on from its last resume point), the Service actors reach it by, and the volume
# holding the run directory. Its CURVE keys come from the Secret ponder-keys
# (deploy/README.md makes it with `ponder keygen`): its own secret key, and
# the actors' public key as the one client it admits. Its pod carries the
# usual prometheus.io annotations for its metrics on port 9100.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: runs
  labels: {app.kubernetes.io/name: ponder}
spec:
  accessModes: [ReadWriteOnce]
  resources:
    requests:
      storage: 1Gi
---
apiVersion: v1
kind: Service
metadata:
  name: learner
  labels: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: learner}
spec:
  selector: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: learner}
  ports:
    - name: ponder
      port: 5555
      targetPort: ponder
---
apiVersion: batch/v1
kind: Job
metadata:
  name: learner
  labels: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: learner}
spec:
  parallelism: 1
  completions: 1
  # A crashed or preempted learner restarts and resumes its run
  # (--resume); after four failures in a row the Job is left failed for you
  # to inspect.
  backoffLimit: 4
  template:
    metadata:
      labels: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: learner}
      # A Prometheus that discovers pods by these scrapes the learner's
      # metrics (--metrics_bind; docs/metrics.md).
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9100"
        prometheus.io/path: /metrics
    spec:
      restartPolicy: OnFailure
      # SIGTERM makes the learner write its report and checkpoint first.
      terminationGracePeriodSeconds: 60
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: learner
          image: ponder
          args:
            - learner
            - --actors=2  # set from the actors' replicas by kustomization.yaml
            - --flagfile=/config/experiment.flags
            - --bind=tcp://*:5555
            - --curve_key=/keys/learner.key
            - --authorized_keys=/keys/clients
            - --out=/runs/experiment
            - --resume
            - --metrics_bind=0.0.0.0:9100
          ports:
            - name: ponder
              containerPort: 5555
            - name: metrics
              containerPort: 9100
          # The probes hold the actors' key: only admitted clients get an answer.
          readinessProbe:
            exec:
              command: [ponder, probe, --connect=tcp://127.0.0.1:5555, --timeout=2s,
                        --curve_key=/keys/actor.key, --learner_key=/keys/learner.pub]
            periodSeconds: 5
            timeoutSeconds: 5
          # Lenient: a learner killed mid-run loses the run.
          livenessProbe:
            exec:
              command: [ponder, probe, --connect=tcp://127.0.0.1:5555, --timeout=2s,
                        --curve_key=/keys/actor.key, --learner_key=/keys/learner.pub]
            initialDelaySeconds: 10
            periodSeconds: 20
            timeoutSeconds: 5
            failureThreshold: 6
          resources:
            requests: {cpu: "1", memory: 1Gi}
            limits: {cpu: "2", memory: 2Gi}
          securityContext:
            allowPrivilegeEscalation: false
          volumeMounts:
            - {name: config, mountPath: /config, readOnly: true}
            - {name: keys, mountPath: /keys, readOnly: true}
            - {name: runs, mountPath: /runs}
        # Keeps the pod, and so the run directory, reachable by `kubectl cp`
        # after the learner has exited.
        - name: results
          image: ponder
          # sleep alone, as PID 1, would ignore SIGTERM and hold up deletion.
          command: [sh, -c, 'trap "exit 0" TERM; sleep infinity & wait']
          resources:
            requests: {cpu: 10m, memory: 16Mi}
            limits: {cpu: 100m, memory: 64Mi}
          securityContext:
            allowPrivilegeEscalation: false
          volumeMounts:
            - {name: runs, mountPath: /runs}
      volumes:
        - name: config
          configMap: {name: experiment}
        # 0400, made 0440 for fsGroup: ponder refuses a secret key file that
        # other users can read.
        - name: keys
          secret:
            secretName: ponder-keys
            defaultMode: 0400
            items:
              - {key: learner.key, path: learner.key}
              - {key: learner.pub, path: learner.pub}
              - {key: actor.key, path: actor.key}
              - {key: actor.pub, path: clients/actor.pub}
        - name: runs
          persistentVolumeClaim: {claimName: runs}
