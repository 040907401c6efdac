#!/bin/sh
# hbf bench test stand-in for `hbf plan`: never answers.
exec sleep 60
