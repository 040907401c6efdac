#!/bin/sh
# hbf bench test stand-in for `hbf plan`: crashes at once.
echo "about to crash" >&2
kill -SEGV $$
