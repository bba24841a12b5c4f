# ribfarm on Debian bookworm: one image for the coordinator, the workers and the client.
#   docker build -f deploy/docker/Dockerfile -t ribfarm .
# Dependencies come from deploy/install-deps.sh and the build from deploy/build.sh, as on a
# host; the runtime stage keeps the installed packages and the three programs.
FROM debian:bookworm AS build
WORKDIR /src
COPY deploy/install-deps.sh deploy/install-deps.sh
RUN deploy/install-deps.sh && rm -rf /var/lib/apt/lists/*
COPY . .
RUN deploy/build.sh /src/build \
 && cmake --install /src/build --prefix /opt/ribfarm

FROM build AS runtime
RUN useradd --system --uid 7370 --user-group --create-home --home-dir /var/lib/ribfarm ribfarm \
 && mkdir -p /srv/ribfarm /var/cache/ribfarm-worker \
 && chown ribfarm:ribfarm /srv/ribfarm /var/cache/ribfarm-worker \
 && rm -rf /src
ENV PATH=/opt/ribfarm/bin:$PATH
USER ribfarm
WORKDIR /var/lib/ribfarm
# 7370: workers and clients (CURVE); 7371: raw RIB (when enabled); 9370: Prometheus metrics.
EXPOSE 7370 7371 9370
CMD ["ribfarm-coordinator", "--help"]
