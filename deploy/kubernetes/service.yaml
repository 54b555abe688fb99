# inbetween inside the cluster: http://inbetween:8080 (the pods that are ready).
apiVersion: v1
kind: Service
metadata:
  name: inbetween
  labels:
    app.kubernetes.io/name: inbetween
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: inbetween
  ports:
    - name: http
      port: 8080
      targetPort: http
      protocol: TCP
