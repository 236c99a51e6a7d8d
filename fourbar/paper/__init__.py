"""The paper as data (:mod:`fourbar.paper.printed`) and its verification
(:mod:`fourbar.paper.verify`): printed vs derived vs computed."""
