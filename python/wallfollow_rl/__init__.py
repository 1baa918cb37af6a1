"""The package's Python side: the evaluation and experiment tools that scripts/ runs (the messages
of the package are generated into this package too, as wallfollow_rl.msg and wallfollow_rl.srv)."""
