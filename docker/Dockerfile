# The workspace on Debian 12, for users on other distributions. Runs the same setup script as a bare
# machine, so the image and scripts/setup never drift apart.
#   docker build -f docker/Dockerfile -t tb3_fsr .
#   docker run --rm -v "$PWD/results:/ws/results" tb3_fsr            # the headless demo
#   docker run --rm tb3_fsr ./run test                                # every test
FROM debian:bookworm
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /ws
# Packages first, in their own layer, so code changes do not reinstall them.
COPY scripts/packages.txt scripts/env.sh scripts/setup /ws/scripts/
RUN /ws/scripts/setup --no-build && rm -rf /var/lib/apt/lists/*
COPY . /ws
RUN rm -rf build devel .scratch && ./run setup
CMD ["./run", "demo"]
