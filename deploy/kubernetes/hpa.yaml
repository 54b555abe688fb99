# 2 to 10 pods, aiming at 70% of the CPU they request (2 CPUs each): a pod
# whose two compute slots are busy most of the time gets company. Scaling
# down waits 5 minutes of lower load, one pod a minute at most.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: inbetween
  labels:
    app.kubernetes.io/name: inbetween
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: inbetween
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
      policies:
        - type: Pods
          value: 1
          periodSeconds: 60
