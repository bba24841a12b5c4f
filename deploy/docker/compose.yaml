# A coordinator and N workers on one Docker host (or a swarm):
#   deploy/docker/make-keys.sh deploy/docker/keys     # once: CURVE keys for all three roles
#   docker compose -f deploy/docker/compose.yaml up -d --scale worker=4
#   docker compose -f deploy/docker/compose.yaml run --rm client submit /srv/ribfarm/scene.rib --out /srv/ribfarm/out --wait
# Frames land in the "output" volume; the coordinator's SQLite state in "state".
name: ribfarm

x-image: &image
  image: ribfarm:latest
  build:
    context: ../..
    dockerfile: deploy/docker/Dockerfile

services:
  coordinator:
    <<: *image
    command:
      - ribfarm-coordinator
      - --listen=tcp://0.0.0.0:7370
      - --state=/var/lib/ribfarm/state
      - --curve-key=/run/ribfarm/keys/coordinator.key
      - --authorized-keys=/run/ribfarm/keys/authorized
      - --output-root=/srv/ribfarm
      - --metrics-port=9370
      - --metrics-host=0.0.0.0
    volumes:
      - state:/var/lib/ribfarm
      - output:/srv/ribfarm
      - ./keys:/run/ribfarm/keys:ro
    ports:
      - "7370:7370"
      - "9370:9370"
    restart: unless-stopped

  worker:
    <<: *image
    command:
      - ribfarm-worker
      - --coordinator=tcp://coordinator:7370
      - --coordinator-key=/run/ribfarm/keys/coordinator.pub
      - --key=/run/ribfarm/keys/worker.key
      - --cache=/var/cache/ribfarm-worker
    volumes:
      - ./keys:/run/ribfarm/keys:ro
    depends_on:
      - coordinator
    restart: unless-stopped
    deploy:
      replicas: 2

  client:
    <<: *image
    profiles: ["client"]
    entrypoint:
      - ribfarm
      - --coordinator=tcp://coordinator:7370
      - --coordinator-key=/run/ribfarm/keys/coordinator.pub
      - --key=/run/ribfarm/keys/client.key
    volumes:
      - output:/srv/ribfarm
      - ./keys:/run/ribfarm/keys:ro

volumes:
  state:
  output:
