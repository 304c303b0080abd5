# The batch renderer: `npm run render` with Debian's Chromium (software WebGL2 through SwiftShader,
# or the GPU where the node lends one). Build from the repository's root:
#   docker build -f docs/batch/Dockerfile -t windshield-rain-render .
#   docker run --rm --shm-size=1g -v "$PWD/data:/data" windshield-rain-render \
#     --input /data/in --out /data/out --ground-truth --output-images --format none
FROM node:20-bookworm-slim

# Chromium from Debian (never a downloaded browser), fonts for its pages, git for the manifest's commit
RUN apt-get update \
 && apt-get install -y --no-install-recommends chromium fonts-dejavu-core git ca-certificates \
 && rm -rf /var/lib/apt/lists/*

WORKDIR /app
COPY package.json package-lock.json ./
RUN npm ci --no-audit --no-fund
COPY . .
# the project built and type-checked: a broken checkout fails here, not on the cluster
RUN npm run build && npx tsc --noEmit

ENV CHROMIUM_PATH=/usr/bin/chromium
# one render per container: the flags of `npm run render` (see docs/batch.md), e.g. --shard i/n
ENTRYPOINT ["npx", "tsx", "scripts/render.ts"]
CMD ["--help"]
