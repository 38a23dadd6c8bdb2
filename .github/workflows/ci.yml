# The same gate as the project's own CI, for a fork on a hosted runner: `.ci/run` (install the
# Debian packages, then `make test`) in a Debian 12 container, as root.
name: ci
on: [push, pull_request]
jobs:
  test:
    runs-on: ubuntu-latest
    container: debian:12
    timeout-minutes: 60
    steps:
      - name: git for the checkout
        run: apt-get update -qq && apt-get install -y -qq --no-install-recommends git ca-certificates
      - uses: actions/checkout@v4
      - name: .ci/run
        env:
          CI: "true"
        run: bash .ci/run
