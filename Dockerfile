# mjrescue in a container: for sweeps on Kubernetes (docs/sweeps.md), or anywhere else.
# Debian 12 with exactly the packages scripts/setup.sh installs, mjrescue built with cmake
# and on PATH, rendering headless through Mesa's surfaceless EGL platform.
#
#   docker build -t mjrescue:latest .
#   docker run --rm -v "$PWD:/data" mjrescue:latest \
#       mjrescue sweep scenes/sweeps/tiny_no_render.yaml --out out/tiny
FROM debian:12

ENV DEBIAN_FRONTEND=noninteractive \
    EGL_PLATFORM=surfaceless

# The packages, from the setup script alone (one list for the machine and the image), in a
# layer of their own that a source change keeps.
COPY scripts/setup.sh /opt/mjrescue/scripts/setup.sh
RUN bash /opt/mjrescue/scripts/setup.sh \
 && rm -rf /var/lib/apt/lists/*

# The source tree, without build folders (.dockerignore). The binary finds the shipped
# worlds and cascades in it, so it stays where it was built.
COPY . /opt/mjrescue
WORKDIR /opt/mjrescue
RUN cmake -S . -B build -DCMAKE_BUILD_TYPE=Release \
        -DMJRESCUE_BUILD_TESTS=OFF -DMJRESCUE_BUILD_BENCH=OFF \
 && cmake --build build -j"$(nproc)" --target mjrescue \
 && ln -s /opt/mjrescue/build/apps/mjrescue /usr/local/bin/mjrescue \
 && mjrescue scenes list > /dev/null

# Sweeps read and write the shared folder, mounted here.
WORKDIR /data
CMD ["mjrescue", "--help"]
