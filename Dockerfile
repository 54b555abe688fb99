# Multi-stage build: compile with the Rust toolchain, run on a slim Debian
# image as an unprivileged user.
FROM rust:1-slim-bookworm AS build
WORKDIR /src
# Dependencies first, so that they are cached across source changes.
# The manifest names its benches, so their files must be there too.
COPY Cargo.toml Cargo.lock ./
COPY benches ./benches
RUN mkdir src && echo 'fn main() {}' > src/main.rs && touch src/lib.rs \
    && cargo build --release --locked --bin inbetween && rm -rf src
COPY openapi.yaml ./
COPY src ./src
RUN touch src/main.rs src/lib.rs && cargo build --release --locked --bin inbetween

FROM debian:bookworm-slim
RUN useradd --system --uid 10001 --no-create-home --shell /usr/sbin/nologin inbetween
COPY --from=build /src/target/release/inbetween /usr/local/bin/inbetween
USER 10001
ENV INBETWEEN_ADDR=0.0.0.0:8080 \
    INBETWEEN_LOG_FORMAT=json
EXPOSE 8080
STOPSIGNAL SIGTERM
ENTRYPOINT ["/usr/local/bin/inbetween"]
