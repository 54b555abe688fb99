# inbetween: the service's pods. Apply the whole folder:
#   kubectl apply -f deploy/kubernetes/
# The image is the repository's Dockerfile (`docker build -t inbetween:0.1.0 .`),
# pushed where the cluster pulls from: replace `image:` below.
#
# Sizes, kept in step (see the README, "Deploying on Kubernetes"):
# - 1 CPU per pod and INBETWEEN_CONCURRENCY_LIMIT=1: one compute slot per
#   CPU the pod may use (scale out with pods; the HPA's minimum of 2 needs
#   2 CPUs free in the cluster).
# - 640Mi of memory: the 512 MiB memory budget (INBETWEEN_MEMORY_BUDGET_BYTES,
#   what answers in progress may take together) plus 128 MiB for the process
#   itself (its RSS is under 70 MiB serving one 1M-sample answer).
# - requests equal limits: Guaranteed QoS, and the HPA's CPU percentage is of
#   the same CPU the pod can use.
#
# Stopping (a rollout, a scale-down, a drain): the pod leaves the Service's
# endpoints at once; preStop waits 5 s so that every kube-proxy and load
# balancer has stopped sending to it, while the server still accepts; then
# SIGTERM: /readyz turns 503, the listener closes, in-flight requests finish
# within INBETWEEN_SHUTDOWN_GRACE_MS (30 s) and the process exits 0. The
# grace period covers both: 5 + 30 s, and 10 s to spare.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: inbetween
  labels:
    app.kubernetes.io/name: inbetween
spec:
  # No `replicas`: the HorizontalPodAutoscaler (hpa.yaml) owns the count, and
  # re-applying this file does not reset it.
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: inbetween
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 25%
      maxUnavailable: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: inbetween
    spec:
      terminationGracePeriodSeconds: 45
      automountServiceAccountToken: false
      # No INBETWEEN_SERVICE_HOST / INBETWEEN_PORT=tcp://... variables from the
      # Service named inbetween: they share the prefix of the server's own.
      enableServiceLinks: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: inbetween
      containers:
        - name: inbetween
          image: inbetween:0.1.0
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          env:
            # IPv4; on an IPv6-only cluster, "[::]:8080".
            - name: INBETWEEN_ADDR
              value: "0.0.0.0:8080"
            - name: INBETWEEN_LOG_FORMAT
              value: json
            - name: INBETWEEN_CONCURRENCY_LIMIT
              value: "1"
            - name: INBETWEEN_MEMORY_BUDGET_BYTES
              value: "536870912"
            - name: INBETWEEN_SHUTDOWN_GRACE_MS
              value: "30000"
          resources:
            requests:
              cpu: "1"
              memory: 640Mi
            limits:
              cpu: "1"
              memory: 640Mi
          # Neither probe waits for a compute slot, so a busy pod still answers.
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 10
            timeoutSeconds: 2
            failureThreshold: 3
          readinessProbe:
            httpGet:
              path: /readyz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          lifecycle:
            # The kubelet sleeps (Kubernetes 1.30 and later): nothing runs in
            # the container. On an older cluster use
            # `exec: {command: ["/bin/sleep", "5"]}` (the image is Debian slim).
            preStop:
              sleep:
                seconds: 5
          # The server writes nothing: no volume, not even /tmp.
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            privileged: false
            runAsNonRoot: true
            capabilities:
              drop: ["ALL"]
