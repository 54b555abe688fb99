# A node drain (kubectl drain, a cluster upgrade) takes at most one pod away
# at a time; the HPA keeps at least two.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: inbetween
  labels:
    app.kubernetes.io/name: inbetween
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: inbetween
