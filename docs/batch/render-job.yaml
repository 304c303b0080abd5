# A Kubernetes Indexed Job: 8 shards of one dataset render, 4 at a time. Each pod renders its
# share (--shard $JOB_COMPLETION_INDEX/8: every 8th clip of a folder of clips, or an 8th of the
# frames of one clip) into the shared volume; the shards' files do not collide.
apiVersion: batch/v1
kind: Job
metadata:
  name: windshield-rain-render
  labels:
    app.kubernetes.io/name: windshield-rain-render
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 4
  backoffLimitPerIndex: 2
  maxFailedIndexes: 2
  template:
    metadata:
      labels:
        app.kubernetes.io/name: windshield-rain-render
    spec:
      restartPolicy: Never
      containers:
        - name: render
          image: registry.example.com/windshield-rain-render:0.1.0
          command: ["sh", "-c"]
          args:
            - >-
              exec npx tsx scripts/render.ts
              --input /data/in --out /data/out
              --preset highway-heavy-rain --seed 7
              --camera-model dashcam --size 1280x720
              --ground-truth --output-images --format none
              --shard "${JOB_COMPLETION_INDEX}/8"
          resources:
            requests:
              cpu: "2"
              memory: 4Gi
            limits:
              memory: 8Gi
          volumeMounts:
            - name: data
              mountPath: /data
            - name: shm
              mountPath: /dev/shm
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: windshield-rain-data
        # Chromium needs more shared memory than a container's default 64 MB
        - name: shm
          emptyDir:
            medium: Memory
            sizeLimit: 1Gi
