# Kubernetes with the KubeRay operator: a RayCluster of the mlsweep image, and the
# service as a Deployment that reaches the head through its Service.
#   kubectl create secret generic mlsweep --from-literal=db=postgresql://... --from-literal=token=... \
#       --from-literal=ray-token=$(openssl rand -hex 32)
# Ray 2.61 runs with token authentication: every node and driver gets the same RAY_AUTH_TOKEN.
#   kubectl apply -f deploy/kuberay.yaml
apiVersion: ray.io/v1
kind: RayCluster
metadata:
  name: mlsweep
spec:
  rayVersion: "2.61.0"
  headGroupSpec:
    rayStartParams:
      num-cpus: "1"
      include-dashboard: "false"
      disable-usage-stats: "true"
    template:
      spec:
        containers:
          - name: ray-head
            image: mlsweep
            env:
              - name: RAY_AUTH_TOKEN
                valueFrom: {secretKeyRef: {name: mlsweep, key: ray-token}}
            ports:
              - {containerPort: 6379, name: gcs}
  workerGroupSpecs:
    - groupName: workers
      replicas: 2
      minReplicas: 1
      maxReplicas: 8
      rayStartParams:
        num-cpus: "1"
        disable-usage-stats: "true"
      template:
        spec:
          containers:
            - name: ray-worker
              image: mlsweep
              env:
                - name: RAY_AUTH_TOKEN
                  valueFrom: {secretKeyRef: {name: mlsweep, key: ray-token}}
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: mlsweep-service
spec:
  replicas: 1
  selector:
    matchLabels: {app: mlsweep-service}
  template:
    metadata:
      labels: {app: mlsweep-service}
    spec:
      containers:
        - name: service
          image: mlsweep
          args: ["serve", "--host", "0.0.0.0", "--port", "8000"]
          env:
            - name: RAY_ADDRESS
              value: mlsweep-head-svc:6379
            - name: MLSWEEP_DB
              valueFrom: {secretKeyRef: {name: mlsweep, key: db}}
            - name: MLSWEEP_API_TOKEN
              valueFrom: {secretKeyRef: {name: mlsweep, key: token}}
            - name: RAY_AUTH_TOKEN
              valueFrom: {secretKeyRef: {name: mlsweep, key: ray-token}}
          ports:
            - containerPort: 8000
          readinessProbe:
            httpGet: {path: /health, port: 8000}
---
apiVersion: v1
kind: Service
metadata:
  name: mlsweep-service
spec:
  selector: {app: mlsweep-service}
  ports:
    - {port: 8000, targetPort: 8000}
