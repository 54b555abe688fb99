# Multi-stage build: compile with the Rust toolchain, run on a slim Debian
# image as an unprivileged user.
FROM rust:1-slim-bookworm AS build
WORKDIR /src
# Dependencies first, so that they are cached across source changes: the
# manifest and lock file, and a dummy crate in their place. Cargo reads every
# target the manifest names, so the `[[bench]]` files (splines, arc_length,
# requests) must be there too; examples/ and tests/ are found by
# auto-discovery only, so the build needs neither.
COPY Cargo.toml Cargo.lock ./
# The target CPU (x86-64-v2 on x86-64) is set there, for dependencies too.
COPY .cargo ./.cargo
COPY benches ./benches
RUN mkdir src && echo 'fn main() {}' > src/main.rs && touch src/lib.rs \
    && cargo build --release --locked --bin inbetween && rm -rf src
# The binary embeds openapi.yaml (served at GET /openapi.yaml) and the
# playground page.
COPY openapi.yaml ./
COPY src ./src
RUN touch src/main.rs src/lib.rs && cargo build --release --locked --bin inbetween

FROM debian:bookworm-slim
RUN groupadd --system --gid 10001 inbetween \
    && useradd --system --uid 10001 --gid 10001 --no-create-home --shell /usr/sbin/nologin inbetween
COPY --from=build /src/target/release/inbetween /usr/local/bin/inbetween
# The service writes nothing to disk (logs go to stdout, no temporary files),
# so the container runs with a read-only root filesystem:
# `docker run --read-only`, or `readOnlyRootFilesystem: true` in Kubernetes
# (deploy/kubernetes/deployment.yaml).
USER 10001:10001
ENV INBETWEEN_ADDR=0.0.0.0:8080 \
    INBETWEEN_LOG_FORMAT=json
EXPOSE 8080
# Healthy while GET /readyz answers 200: the binary asks itself (the image
# has no curl). It turns unhealthy when the server starts draining. The
# address is the one above; a container started on another port needs
# `--health-cmd` to match.
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD ["/usr/local/bin/inbetween", "healthcheck", "--addr", "127.0.0.1:8080", "--timeout-ms", "2000"]
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/inbetween"]
