"""Python side of tb3_fsr: mapping, bag analysis and plotting tools."""
