"""The paper as data ([`fourbar.paper.printed`][fourbar.paper.printed]) and its verification
([`fourbar.paper.verify`][fourbar.paper.verify]): printed vs derived vs computed."""
