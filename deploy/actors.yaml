# The actors: a Deployment whose replica count is the number of actors
# (kustomization.yaml sets it and passes it on to the learner's --actors).
# Every actor holds the same client key pair from the Secret ponder-keys and
# the learner's public key, so it talks only to that learner.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: actors
  labels: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: actor}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: actor}
  template:
    metadata:
      labels: {app.kubernetes.io/name: ponder, app.kubernetes.io/component: actor}
    spec:
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
      containers:
        - name: actor
          image: ponder
          args:
            - actor
            - --flagfile=/config/experiment.flags
            - --connect=tcp://learner:5555
            - --curve_key=/keys/actor.key
            - --learner_key=/keys/learner.pub
          # Ready once the learner answers. No liveness probe: an actor that
          # loses its learner retries on its own, and restarting it would not
          # help.
          readinessProbe:
            exec:
              command: [ponder, probe, --connect=tcp://learner:5555, --timeout=2s,
                        --curve_key=/keys/actor.key, --learner_key=/keys/learner.pub]
            periodSeconds: 10
            timeoutSeconds: 5
          resources:
            requests: {cpu: "1", memory: 512Mi}
            limits: {cpu: "1", memory: 1Gi}
          securityContext:
            allowPrivilegeEscalation: false
          volumeMounts:
            - {name: config, mountPath: /config, readOnly: true}
            - {name: keys, mountPath: /keys, readOnly: true}
      volumes:
        - name: config
          configMap: {name: experiment}
        # 0400, made 0440 for fsGroup; no learner secret key here.
        - name: keys
          secret:
            secretName: ponder-keys
            defaultMode: 0400
            items:
              - {key: actor.key, path: actor.key}
              - {key: learner.pub, path: learner.pub}
