#!/usr/bin/python3
"""Checks editors/sdf.tmLanguage.json against grammar/sdf.ebnf, grammar/reference.md
and the examples, so that the editor grammar cannot drift from the language.

    check_textmate_grammar.py PROJECT_ROOT [--grammar FILE] [--ebnf FILE] [--reference FILE]

(or the environment variables SDFC_TM_GRAMMAR, SDFC_EBNF, SDFC_REFERENCE): point one of them
at a modified copy to see the check fail without touching the real files.

What it checks (each failure says what drifted, and the script exits 1):
  1. The grammar's shape: JSON with scopeName source.sdf, fileTypes, patterns and repository;
     every include "#x" names a repository entry, every entry is used, every scope ends in
     ".sdf", every capture number exists in its regex, every regex compiles with Python's re
     and stays in the regex subset below.
  2. Keywords and operators: every quoted word of the EBNF's syntax rules (above its Tokens
     section) is matched by the grammar's "keywords" rule and highlighted as keyword.* in
     every context tried; no other word gets a keyword scope anywhere. Every quoted
     punctuation literal of the syntax rules is highlighted as an operator or punctuation,
     and no other character is.
     The EBNF's token rules (name, number, string) are sampled: random strings generated
     from the EBNF productions themselves must each come out as one name, one number
     (constant.numeric) or one string token.
  3. The built-in names of grammar/reference.md (its Primitives table, the blocks its
     headings name, the functions and the constant of its Expressions paragraph, which must
     also agree with the EBNF's comment) are exactly the ones the grammar highlights as
     support.type / support.function / support.constant.
  4. A small tokenizer runs the grammar as TextMate does (below) over every example scene
     and compares it with a transcription of compiler/syntax/lexer.cpp: comments, numbers
     (signs included: `0 -1 0` against `a-1`), strings, names, operators. Then a few tokens
     of the examples and of the EBNF's own examples are checked by scope.
  5. editors/package.json (the VS Code manifest), if present, points at this grammar.

The tokenizer: at each position every pattern of the current rule (includes flattened in
order) is searched from there; the match that starts first wins, ties go to the pattern
listed first, and the end pattern of an open begin/end rule is tried before the patterns
inside it. That is TextMate's (and vscode-textmate's) rule; lines are fed one at a time,
each with its "\\n", and begin/end rules may span lines.

The regex subset: TextMate, VS Code and Sublime use Oniguruma, GitHub's Linguist compiles
grammars with PCRE, and this test uses Python's re. So the grammar keeps to what the three
read alike: explicit ASCII classes ([A-Za-z0-9_]) instead of \\w \\d \\b (whose Unicode
meaning differs), fixed-width lookbehind only, and none of possessive quantifiers (x*+),
atomic groups (?>...), named groups, conditionals, \\h \\H \\G \\K \\A \\z \\Z \\R \\X \\p{..}
\\k<..>, POSIX brackets [[:alpha:]], nested classes or class intersection (&&).
Only the Python standard library is used.
"""

import argparse
import json
import os
import random
import re
import sys
import warnings

WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
FULL_WORD = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class Checker:
    def __init__(self):
        self.failures = []
        self.section = ""

    def start(self, title):
        self.section = title
        print(f"-- {title}")

    def fail(self, message):
        self.failures.append(f"[{self.section}] {message}")
        print(f"FAIL: {message}")

    def check(self, condition, message):
        if not condition:
            self.fail(message)
        return condition


# ---------------------------------------------------------------------------------------------
# The EBNF


class Ebnf:
    """grammar/sdf.ebnf read into rules (name -> expression tree), in order."""

    def __init__(self, text):
        self.text = text
        self.rules = {}
        self.order = []
        self.lexical = set()  # rules in the Tokens section
        self.comments = []
        self._parse(self._tokens(text))

    @staticmethod
    def _tokens(text):
        tokens = []
        i, n = 0, len(text)
        while i < n:
            c = text[i]
            if text.startswith("(*", i):
                j = text.find("*)", i + 2)
                if j < 0:
                    raise ValueError("unclosed (* comment")
                tokens.append(("comment", text[i + 2:j]))
                i = j + 2
            elif c in "\"'":
                j = text.find(c, i + 1)
                if j < 0:
                    raise ValueError(f"unclosed literal at offset {i}")
                tokens.append(("lit", text[i + 1:j]))
                i = j + 1
            elif c == "?":
                j = text.find("?", i + 1)
                if j < 0:
                    raise ValueError(f"unclosed ? special sequence at offset {i}")
                tokens.append(("special", text[i + 1:j].strip()))
                i = j + 1
            elif text.startswith("...", i):
                tokens.append(("sym", "..."))
                i += 3
            elif c.isspace():
                i += 1
            elif c.isalpha() or c == "_":
                m = re.compile(r"[A-Za-z_][A-Za-z0-9_]*").match(text, i)
                tokens.append(("id", m.group()))
                i = m.end()
            elif c in "=;|,[]{}()":
                tokens.append(("sym", c))
                i += 1
            else:
                raise ValueError(f"unexpected {c!r} at offset {i}")
        return tokens

    def _parse(self, tokens):
        in_tokens_section = False
        rest = []
        for kind, value in tokens:
            if kind == "comment":
                self.comments.append(value)
                if re.search(r"-{2,}\s*Tokens\s*-{2,}", value):
                    in_tokens_section = True
                    rest.append(("marker", None))
                continue
            rest.append((kind, value))
        self.found_tokens_marker = in_tokens_section
        self._toks = rest
        self._pos = 0
        lexical = False
        while self._pos < len(self._toks):
            if self._peek() == ("marker", None):
                lexical = True
                self._pos += 1
                continue
            kind, name = self._next()
            if kind != "id":
                raise ValueError(f"expected a rule name, got {name!r}")
            self._expect("=")
            expr = self._alternatives()
            self._expect(";")
            self.rules[name] = expr
            self.order.append(name)
            if lexical:
                self.lexical.add(name)

    def _peek(self):
        return self._toks[self._pos] if self._pos < len(self._toks) else (None, None)

    def _next(self):
        t = self._peek()
        self._pos += 1
        return t

    def _expect(self, sym):
        t = self._next()
        if t != ("sym", sym):
            raise ValueError(f"expected {sym!r}, got {t[1]!r}")

    def _alternatives(self):
        items = [self._sequence()]
        while self._peek() == ("sym", "|"):
            self._pos += 1
            items.append(self._sequence())
        # "A" | ... | "Z": a range of characters
        out = []
        i = 0
        while i < len(items):
            if items[i] == ("ellipsis",):
                if not out or out[-1][0] != "lit" or i + 1 >= len(items) or items[i + 1][0] != "lit":
                    raise ValueError("'...' must stand between two literals")
                out[-1] = ("range", out[-1][1], items[i + 1][1])
                i += 2
                continue
            out.append(items[i])
            i += 1
        return out[0] if len(out) == 1 else ("alt", out)

    def _sequence(self):
        items = [self._factor()]
        while self._peek() == ("sym", ","):
            self._pos += 1
            items.append(self._factor())
        return items[0] if len(items) == 1 else ("seq", items)

    def _factor(self):
        kind, value = self._next()
        if kind == "lit":
            return ("lit", value)
        if kind == "id":
            return ("ref", value)
        if kind == "special":
            return ("special", value)
        if (kind, value) == ("sym", "..."):
            return ("ellipsis",)
        closers = {"[": ("]", "opt"), "{": ("}", "rep"), "(": (")", "group")}
        if kind == "sym" and value in closers:
            close, what = closers[value]
            inner = self._alternatives()
            self._expect(close)
            return inner if what == "group" else (what, inner)
        raise ValueError(f"unexpected {value!r} in an expression")

    def literals(self, rule):
        out = []

        def walk(node):
            if node[0] == "lit":
                out.append(node[1])
            elif node[0] == "range":
                out.extend([node[1], node[2]])
            elif node[0] in ("alt", "seq"):
                for child in node[1]:
                    walk(child)
            elif node[0] in ("opt", "rep"):
                walk(node[1])

        walk(self.rules[rule])
        return out

    def references(self, rule):
        out = set()

        def walk(node):
            if node[0] == "ref":
                out.add(node[1])
            elif node[0] in ("alt", "seq"):
                for child in node[1]:
                    walk(child)
            elif node[0] in ("opt", "rep"):
                walk(node[1])

        walk(self.rules[rule])
        return out

    def to_regex(self, rule, depth=0):
        """A token rule (no recursion) as a Python regex, to test strings against the EBNF itself."""
        return self._regex(self.rules[rule], depth)

    def _regex(self, node, depth):
        kind = node[0]
        if kind == "lit":
            return re.escape(node[1])
        if kind == "range":
            return f"[{re.escape(node[1])}-{re.escape(node[2])}]"
        if kind == "alt":
            return "(?:" + "|".join(self._regex(child, depth) for child in node[1]) + ")"
        if kind == "seq":
            return "".join(self._regex(child, depth) for child in node[1])
        if kind == "opt":
            return "(?:" + self._regex(node[1], depth) + ")?"
        if kind == "rep":
            return "(?:" + self._regex(node[1], depth) + ")*"
        if kind == "ref":
            if depth > 20:
                raise ValueError(f"rule {node[1]!r} is recursive: not a token rule")
            return "(?:" + self._regex(self.rules[node[1]], depth + 1) + ")"
        if kind == "special":
            return special_regex(node[1])
        raise ValueError(f"cannot turn {node!r} into a regex")

    def sample(self, rule, rnd, depth=0):
        return self._generate(self.rules[rule], rnd, depth)

    def _generate(self, node, rnd, depth):
        kind = node[0]
        if kind == "lit":
            return node[1]
        if kind == "range":
            return chr(rnd.randint(ord(node[1]), ord(node[2])))
        if kind == "alt":
            return self._generate(rnd.choice(node[1]), rnd, depth)
        if kind == "seq":
            return "".join(self._generate(child, rnd, depth) for child in node[1])
        if kind == "opt":
            return self._generate(node[1], rnd, depth) if rnd.random() < 0.5 else ""
        if kind == "rep":
            return "".join(self._generate(node[1], rnd, depth) for _ in range(rnd.randint(0, 3)))
        if kind == "ref":
            if depth > 20:
                raise ValueError("recursion too deep while sampling")
            return self._generate(self.rules[node[1]], rnd, depth + 1)
        if kind == "special":
            return sample_special(node[1], rnd)
        raise ValueError(f"cannot sample {node!r}")


def sample_special(text, rnd):
    """A character for ? ... ? sequences the EBNF uses; an unknown one is an error."""
    if text == "line feed":
        return "\n"
    if text.startswith("any character but"):
        excluded = set(re.findall(r"'(.)'", text))
        if "line feed" in text:
            excluded.add("\n")
        pool = [chr(c) for c in range(32, 127) if chr(c) not in excluded] + ["\u00e9", "\u2192"]
        return rnd.choice(pool)
    raise ValueError(f"this test does not know how to sample ? {text} ?: teach sample_special()")


def special_regex(text):
    if text == "line feed":
        return "\\n"
    if text.startswith("any character but"):
        excluded = set(re.findall(r"'(.)'", text))
        if "line feed" in text:
            excluded.add("\n")
        return "[^" + "".join(re.escape(c) for c in sorted(excluded)) + "]"
    raise ValueError(f"this test does not know ? {text} ?: teach special_regex()")


# ---------------------------------------------------------------------------------------------
# The grammar and a small TextMate tokenizer


class Grammar:
    def __init__(self, data):
        self.data = data
        self.repo = data.get("repository", {}) if isinstance(data.get("repository"), dict) else {}
        self._compiled = {}
        self._flat = {}
        self._serial = 0

    def regex(self, source):
        if source not in self._compiled:
            with warnings.catch_warnings():
                warnings.simplefilter("error")
                self._compiled[source] = re.compile(source)
        return self._compiled[source]

    def resolve(self, include):
        if include in ("$self", "$base"):
            return {"patterns": self.data["patterns"]}
        if include.startswith("#"):
            return self.repo[include[1:]]
        raise KeyError(include)

    def flatten(self, patterns, seen=None):
        key = id(patterns)
        if seen is None and key in self._flat:
            return self._flat[key]
        seen = set() if seen is None else seen
        out = []
        for p in patterns:
            if "include" in p:
                if p["include"] in seen:
                    continue
                target = self.resolve(p["include"])
                if "match" in target or "begin" in target:
                    out.append(target)
                else:
                    out.extend(self.flatten(target.get("patterns", []), seen | {p["include"]}))
            elif "match" in p or "begin" in p:
                out.append(p)
            elif "patterns" in p:
                out.extend(self.flatten(p["patterns"], seen))
        if not seen:
            self._flat[key] = out
        return out

    def tokenize(self, lines):
        """Scopes of every character: a list per line of (scopes, match serial) per character."""
        top = {"patterns": self.flatten(self.data["patterns"]), "end": None,
               "scopes": (self.data.get("scopeName", "source"),)}
        stack = [top]
        result = []
        for line in lines:
            text = line + "\n"
            chars = [None] * len(text)
            pos = 0
            while pos < len(text):
                frame = stack[-1]
                best = None
                if frame["end"] is not None:
                    m = frame["end"].search(text, pos)
                    if m:
                        best = (m.start(), "end", m, None)
                for p in frame["patterns"]:
                    source = p["match"] if "match" in p else p["begin"]
                    m = self.regex(source).search(text, pos)
                    if m and (best is None or m.start() < best[0]):
                        best = (m.start(), "match" if "match" in p else "begin", m, p)
                if best is None:
                    for i in range(pos, len(text)):
                        chars[i] = (frame["scopes"], None)
                    break
                start, kind, m, p = best
                for i in range(pos, start):
                    chars[i] = (frame["scopes"], None)
                self._serial += 1
                if kind == "end":
                    self._paint(chars, m, frame["outer"], frame["end_captures"])
                    stack.pop()
                else:
                    base = frame["scopes"] + ((p["name"],) if "name" in p else ())
                    captures = p.get("captures", {}) if kind == "match" else p.get("beginCaptures", p.get("captures", {}))
                    self._paint(chars, m, base, captures)
                    if kind == "begin":
                        inner = base + ((p["contentName"],) if "contentName" in p else ())
                        stack.append({"patterns": self.flatten(p.get("patterns", [])), "end": self.regex(p["end"]),
                                      "scopes": inner, "outer": base,
                                      "end_captures": p.get("endCaptures", p.get("captures", {}))})
                if m.end() > pos:
                    pos = m.end()
                elif kind == "match":  # an empty match would loop: step over one character
                    chars[pos] = (frame["scopes"], None)
                    pos += 1
            result.append(chars[:len(line)])
        return result

    def _paint(self, chars, m, base, captures):
        serial = self._serial
        per_char = {i: list(base) for i in range(m.start(), m.end())}
        for key in sorted(captures, key=lambda k: int(k)):
            group = int(key)
            if group > (m.re.groups) or m.start(group) < 0:
                continue
            name = captures[key].get("name")
            if not name:
                continue
            for i in range(m.start(group), m.end(group)):
                per_char[i].append(name)
        for i, scopes in per_char.items():
            chars[i] = (tuple(scopes), serial)

    def line(self, text):
        return self.tokenize([text])[0]


def has_scope(scopes, prefix):
    return any(s == prefix or s.startswith(prefix + ".") for s in scopes)


def describe(chars, start, end):
    seen = []
    for i in range(start, end):
        s = " ".join(chars[i][0][1:]) or "(no scope)"
        if not seen or seen[-1] != s:
            seen.append(s)
    return " | ".join(seen)


def span_has(chars, start, end, prefix, one_match=True):
    if not all(has_scope(chars[i][0], prefix) for i in range(start, end)):
        return False
    if one_match:
        serials = {chars[i][1] for i in range(start, end)}
        if len(serials) != 1 or None in serials:
            return False
    return True


def span_has_any(chars, start, end, prefixes):
    return any(has_scope(chars[i][0], p) for i in range(start, end) for p in prefixes)


# ---------------------------------------------------------------------------------------------
# 1. The grammar's shape


SUBSET_ESCAPES = set("hHGKAzZRXpPkwWdDbB")


def subset_problems(source):
    """Constructs outside the Oniguruma/PCRE/Python common subset."""
    problems = []
    i, n = 0, len(source)
    in_class = False
    class_start = 0
    while i < n:
        c = source[i]
        if c == "\\":
            e = source[i + 1] if i + 1 < n else ""
            if e in SUBSET_ESCAPES:
                problems.append(f"\\{e}")
            i += 2
            continue
        if in_class:
            if c == "]" and i > class_start:
                in_class = False
            elif c == "[":
                problems.append("'[' inside a character class (POSIX bracket or nested class)")
            elif source.startswith("&&", i):
                problems.append("class intersection &&")
            i += 1
            continue
        if c == "[":
            in_class = True
            class_start = i + 1
            if source.startswith("^", i + 1):
                class_start += 1
            if source.startswith("]", class_start):
                class_start += 1  # a leading ']' is literal
            i += 1
            continue
        if c in "*+?}":
            if i + 1 < n and source[i + 1] == "+":
                problems.append(f"possessive quantifier {c}+")
            i += 1
            continue
        if source.startswith("(?", i):
            rest = source[i + 2:i + 4]
            if rest.startswith(">"):
                problems.append("atomic group (?>")
            elif rest.startswith("P") or (rest.startswith("<") and rest[1:2] not in ("=", "!")):
                problems.append("named group")
            elif rest.startswith("("):
                problems.append("conditional (?(")
            elif rest[:1] not in (":", "=", "!", "<"):
                problems.append(f"inline group (?{rest[:1]}")
            i += 2
            continue
        i += 1
    if in_class:
        problems.append("unclosed character class")
    return problems


def walk_rules(node, path, visit):
    """Calls visit(rule, path) for every rule object below node."""
    if isinstance(node, dict):
        visit(node, path)
        for key in ("patterns",):
            if isinstance(node.get(key), list):
                for i, child in enumerate(node[key]):
                    walk_rules(child, f"{path}.{key}[{i}]", visit)


def check_structure(ck, data):
    ck.start("1. grammar structure")
    if not ck.check(isinstance(data, dict), "the grammar is not a JSON object"):
        return False
    ck.check(data.get("scopeName") == "source.sdf", f"scopeName is {data.get('scopeName')!r}, expected 'source.sdf'")
    ck.check(isinstance(data.get("fileTypes"), list) and "sdf" in data["fileTypes"],
             f"fileTypes {data.get('fileTypes')!r} must list 'sdf'")
    ck.check(isinstance(data.get("name"), str) and data["name"], "the grammar has no name")
    ok = ck.check(isinstance(data.get("patterns"), list) and bool(data["patterns"]), "the grammar has no top-level patterns")
    ok &= ck.check(isinstance(data.get("repository"), dict) and bool(data["repository"]), "the grammar has no repository")
    if not ok:
        return False
    repo = data["repository"]
    regex_ok = True

    def visit(rule, path):
        nonlocal regex_ok
        if not isinstance(rule, dict):
            ck.fail(f"{path}: a rule must be an object")
            return
        if "include" in rule:
            inc = rule["include"]
            if inc in ("$self", "$base"):
                pass
            elif inc.startswith("#"):
                ck.check(inc[1:] in repo, f"{path}: include {inc!r} names no repository entry")
            else:
                ck.fail(f"{path}: include {inc!r} reaches outside this grammar")
        kinds = [k for k in ("match", "begin", "include", "patterns") if k in rule]
        ck.check(kinds, f"{path}: a rule needs match, begin/end, include or patterns")
        ck.check(("begin" in rule) == ("end" in rule), f"{path}: begin and end go together")
        ck.check(not ("match" in rule and "begin" in rule), f"{path}: both match and begin")
        for key in ("name", "contentName"):
            if key in rule:
                ck.check(rule[key].endswith(".sdf"), f"{path}: scope {rule[key]!r} does not end in '.sdf'")
        for key in ("match", "begin", "end"):
            if key not in rule:
                continue
            source = rule[key]
            try:
                with warnings.catch_warnings():
                    warnings.simplefilter("error")
                    compiled = re.compile(source)
            except (re.error, FutureWarning, DeprecationWarning) as e:
                ck.fail(f"{path}.{key}: {source!r} does not compile with Python's re: {e}")
                regex_ok = False
                continue
            for problem in subset_problems(source):
                ck.fail(f"{path}.{key}: {source!r} uses {problem}, outside the regex subset "
                        "Oniguruma, PCRE and Python share")
            capture_key = {"match": "captures", "begin": "beginCaptures", "end": "endCaptures"}[key]
            caps = dict(rule.get(capture_key, {}))
            if key != "match" and "captures" in rule:
                caps.update(rule["captures"])
            for group, cap in caps.items():
                if not ck.check(group.isdigit() and int(group) <= compiled.groups,
                                f"{path}.{capture_key}: group {group} does not exist in {source!r}"):
                    continue
                if "name" in cap:
                    ck.check(cap["name"].endswith(".sdf"), f"{path}: scope {cap['name']!r} does not end in '.sdf'")

    walk_rules({"patterns": data["patterns"]}, "patterns", visit)
    for key, rule in repo.items():
        walk_rules(rule, f"repository.{key}", visit)
    # Entries reachable from the top
    reachable = set()
    todo = [{"patterns": data["patterns"]}]
    while todo:
        node = todo.pop()
        found = []
        walk_rules(node, "", lambda r, _p: found.append(r))
        for r in found:
            inc = r.get("include", "")
            if inc.startswith("#") and inc[1:] in repo and inc[1:] not in reachable:
                reachable.add(inc[1:])
                todo.append(repo[inc[1:]])
    for key in sorted(set(repo) - reachable):
        ck.fail(f"repository entry {key!r} is never used")
    return regex_ok


# ---------------------------------------------------------------------------------------------
# 2. Keywords, operators, token rules


KEYWORD_CONTEXTS = [("", ""), ("  ", ""), ("", " foo"), ("", " foo {"), ("", " foo(a) {"), ("", ' "p.sdf"'),
                    ("", " foo = 1"), ("", " 1"), ("x { ", " foo { } }"), ("x { ", " 1 }"),
                    ("x { y 1; ", " foo { } }"), ("} ", " foo {")]
PROPERTY_CONTEXTS = [("", " 1"), ("    ", " 1 2 3"), ("x { ", " 1 }"), ("x { y 1; ", " a }"), ("x {", " 1}")]


def check_keywords(ck, grammar, ebnf, candidates):
    ck.start("2. keywords and punctuation against grammar/sdf.ebnf")
    ck.check(ebnf.found_tokens_marker, "grammar/sdf.ebnf has no '---- Tokens ----' comment: the test cannot tell "
                                       "syntax rules from token rules")
    syntax_literals = []
    for rule in ebnf.order:
        if rule not in ebnf.lexical:
            syntax_literals.extend(ebnf.literals(rule))
    keywords = sorted({lit for lit in syntax_literals if FULL_WORD.match(lit)})
    punctuation = sorted({lit for lit in syntax_literals if not FULL_WORD.match(lit)})
    print(f"   EBNF keywords: {' '.join(keywords)}")
    print(f"   EBNF punctuation: {' '.join(punctuation)}")
    ck.check(keywords, "found no keywords in grammar/sdf.ebnf")

    if not ck.check("keywords" in grammar.repo, "the grammar has no repository entry 'keywords'"):
        keyword_rules = []
    else:
        keyword_rules = grammar.flatten([{"include": "#keywords"}])

    def keyword_rule_matches(word):
        for p in keyword_rules:
            if "match" not in p:
                continue
            m = grammar.regex(p["match"]).match(word)
            if m and m.end() == len(word):
                name = p.get("name", "")
                caps = [c.get("name", "") for c in p.get("captures", {}).values()]
                if name.startswith("keyword.") or any(c.startswith("keyword.") for c in caps):
                    return True
        return False

    grammar_keywords = sorted(w for w in candidates if keyword_rule_matches(w))
    print(f"   grammar keywords: {' '.join(grammar_keywords)}")
    for word in keywords:
        ck.check(keyword_rule_matches(word), f"EBNF keyword {word!r} is not in the grammar's 'keywords' rule")
    for word in grammar_keywords:
        ck.check(word in keywords, f"the grammar's 'keywords' rule has {word!r}, which is not a literal of grammar/sdf.ebnf")

    # In context, with the whole grammar
    for word in sorted(set(candidates) | set(keywords)):
        for prefix, suffix in KEYWORD_CONTEXTS:
            chars = grammar.line(prefix + word + suffix)
            start, end = len(prefix), len(prefix) + len(word)
            if word in keywords:
                if not span_has(chars, start, end, "keyword"):
                    ck.fail(f"EBNF keyword {word!r} is not highlighted as a keyword in {prefix + word + suffix!r}: "
                            f"{describe(chars, start, end)}")
                    break
            elif span_has_any(chars, start, end, ["keyword"]):
                ck.fail(f"{word!r} is highlighted as a keyword in {prefix + word + suffix!r}, "
                        f"but it is no literal of grammar/sdf.ebnf: {describe(chars, start, end)}")
                break
        if word not in keywords and FULL_WORD.match(word):
            for prefix, suffix in PROPERTY_CONTEXTS:
                chars = grammar.line(prefix + word + suffix)
                start, end = len(prefix), len(prefix) + len(word)
                if not span_has(chars, start, end, "variable.other.property"):
                    ck.fail(f"{word!r} at the start of an item is not highlighted as a property in "
                            f"{prefix + word + suffix!r}: {describe(chars, start, end)}")
                    break

    # Punctuation and operators
    def is_operator(chars, start, end):
        scopes = chars[start][0]
        return span_has(chars, start, end, "keyword.operator") or (
            span_has(chars, start, end, "punctuation") and not has_scope(scopes, "punctuation.definition"))

    for lit in punctuation:
        line = f"a {lit} b"
        chars = grammar.line(line)
        ck.check(is_operator(chars, 2, 2 + len(lit)),
                 f"EBNF literal {lit!r} is not highlighted as an operator or punctuation in {line!r}: "
                 f"{describe(chars, 2, 2 + len(lit))}")
    for code in range(33, 127):
        c = chr(code)
        if c.isalnum() or c == "_" or c in punctuation:
            continue
        line = f"a {c} b"
        chars = grammar.line(line)
        ck.check(not is_operator(chars, 2, 3),
                 f"{c!r} is highlighted as an operator or punctuation in {line!r}, but it is no literal of "
                 f"grammar/sdf.ebnf: {describe(chars, 2, 3)}")
    return keywords


TOKEN_RULE_SCOPES = {"number": "constant.numeric", "name": "variable.other", "string": "string.quoted.double"}


def number_probes():
    for sign in ("", "-", "+", "--", "-+"):
        for mantissa in ("0", "7", "12", ".5", "1.", "1.5", ".", "1..", "1.2.3", "", "x1", "0x1f", "1_0"):
            for exponent in ("", "e5", "E5", "e-5", "e+12", "e", "E-", "e+", "e5.1", "d5", "ee5"):
                yield sign + mantissa + exponent


def name_probes():
    yield from ("a", "Z", "_", "__", "_a", "a_1", "a1", "A1b2", "1a", "a-b", "a.b", "\u00e9", "a\u00e9", "\u03c0")


def string_probes():
    yield from ('""', '"a"', '"a b"', '"a#b"', "\"'\"", '"a', 'a"', '"a"b"', '""""', '"\\"', '"\u00e9"', '"\t"')


TOKEN_PROBES = {"number": number_probes, "name": name_probes, "string": string_probes}


def check_token_rules(ck, grammar, ebnf, keywords, builtins):
    ck.start("2b. the EBNF's token rules, sampled")
    used = set()
    for rule in ebnf.order:
        if rule not in ebnf.lexical:
            used |= ebnf.references(rule) & ebnf.lexical
    rnd = random.Random(14)
    for rule in sorted(used):
        if rule == "newline":
            continue
        if not ck.check(rule in TOKEN_RULE_SCOPES,
                        f"grammar/sdf.ebnf has a new token rule {rule!r}: highlight it and add it to TOKEN_RULE_SCOPES"):
            continue
        scope = TOKEN_RULE_SCOPES[rule]
        try:
            samples = {ebnf.sample(rule, rnd) for _ in range(400)}
        except ValueError as e:
            ck.fail(f"cannot sample the EBNF rule {rule!r}: {e}")
            continue
        bad = 0
        for sample in sorted(samples):
            if "\n" in sample or sample in keywords or sample in builtins:
                continue
            contexts = [("x ", ""), ("x (", ")"), ("x 1 ", " 2")] if rule != "string" else [("include ", ""), ("include ", " # c")]
            for prefix, suffix in contexts:
                line = prefix + sample + suffix
                chars = grammar.line(line)
                start, end = len(prefix), len(prefix) + len(sample)
                one = rule != "string"  # a string is three captures of one match
                if not span_has(chars, start, end, scope, one_match=one) or (
                        rule == "string" and len({chars[i][1] for i in range(start, end)}) != 1):
                    bad += 1
                    if bad <= 10:
                        ck.fail(f"{rule} {sample!r} (generated from grammar/sdf.ebnf) is not one {scope} token in "
                                f"{line!r}: {describe(chars, start, end)}")
                    break
            if rule == "number" and sample[0] in "+-":
                # A sign glued to a value before it is an operator: a-1 is a subtraction.
                line = "x a" + sample
                chars = grammar.line(line)
                if not (span_has(chars, 3, 4, "keyword.operator") and span_has(chars, 4, len(line), scope)):
                    bad += 1
                    if bad <= 10:
                        ck.fail(f"in {line!r} the sign must be an operator and {sample[1:]!r} a number: "
                                f"{describe(chars, 2, len(line))}")
            if rule == "number":
                # A number glued to a letter is one invalid number (the lexer's "1.5x").
                line = "x " + sample + "x"
                chars = grammar.line(line)
                if not span_has(chars, 2, len(line), "invalid.illegal"):
                    bad += 1
                    if bad <= 10:
                        ck.fail(f"{sample + 'x'!r} must be one invalid number: {describe(chars, 2, len(line))}")
        # Conversely: what the grammar takes for one such token, the EBNF must accept.
        try:
            accepts = re.compile(ebnf.to_regex(rule) + r"\Z")
        except (ValueError, re.error) as e:
            ck.fail(f"cannot read the EBNF rule {rule!r} as a regex: {e}")
            continue
        probes = set(TOKEN_PROBES[rule]()) | samples
        disagree = 0
        for probe in sorted(probes):
            if "\n" in probe or probe in keywords or probe in builtins:
                continue
            prefix = "include " if rule == "string" else "x "
            line = prefix + probe
            chars = grammar.line(line)
            start, end = len(prefix), len(line)
            grammar_says = span_has(chars, start, end, scope, one_match=False) and len(
                {chars[i][1] for i in range(start, end)}) == 1
            ebnf_says = bool(accepts.match(probe))
            if grammar_says != ebnf_says:
                disagree += 1
                if disagree <= 10:
                    if ebnf_says:
                        ck.fail(f"{probe!r} is a {rule} by grammar/sdf.ebnf, but the grammar gives "
                                f"{describe(chars, start, end)} in {line!r}")
                    else:
                        ck.fail(f"{probe!r} is no {rule} by grammar/sdf.ebnf, but the grammar highlights it as one "
                                f"{scope} token in {line!r}")
        print(f"   {rule}: {len(samples)} samples, {bad} wrong; {len(probes)} probes, {disagree} disagree")


# ---------------------------------------------------------------------------------------------
# 3. Built-in names of reference.md


def reference_lists(ck, reference, ebnf):
    lists = {}
    m = re.search(r"^### Primitives\n(.*?)(?=^#)", reference, re.S | re.M)
    lists["primitive"] = set(re.findall(r"^\| `([a-z_][a-z0-9_]*)` \|", m.group(1), re.M)) if m else set()
    lists["block"] = set(re.findall(r"^#+ [^\n]*?`([a-z_][a-z0-9_]*)(?: [A-Z]+)? \{ \.\.\. \}`", reference, re.M))
    m = re.search(r"\*\*Expressions\*\*(.*?)\n\n", reference, re.S)
    paragraph = m.group(1) if m else ""
    lists["function"] = set(re.findall(r"`([a-z_][a-z0-9_]*)\(", paragraph))
    lists["constant"] = set(re.findall(r"the name `([a-z_][a-z0-9_]*)`", paragraph))
    for kind, names in lists.items():
        ck.check(names, f"found no {kind} names in grammar/reference.md (has its layout changed?)")
    # The EBNF's comment names the functions too: the two documents must agree.
    comment = next((c for c in ebnf.comments if "Functions:" in c), None)
    if ck.check(comment is not None, "grammar/sdf.ebnf no longer has its 'Functions:' comment"):
        ebnf_functions = set(WORD.findall(comment.split("Functions:", 1)[1].split("(", 1)[0]))
        ebnf_constants = set(re.findall(r'"([a-z_][a-z0-9_]*)" is a name', comment))
        ck.check(ebnf_functions == lists["function"],
                 f"functions differ: grammar/sdf.ebnf {sorted(ebnf_functions)}, reference.md {sorted(lists['function'])}")
        ck.check(ebnf_constants == lists["constant"],
                 f"constants differ: grammar/sdf.ebnf {sorted(ebnf_constants)}, reference.md {sorted(lists['constant'])}")
    return lists


def check_builtins(ck, grammar, lists, candidates):
    ck.start("3. built-in names against grammar/reference.md")
    probes = {
        "primitive": ("", " {", "support.type.primitive"),
        "block": ("", " {", "support.type.block"),
        "function": ("x ", "(1)", "support.function"),
        "constant": ("x ", "", "support.constant"),
    }
    for kind, (prefix, suffix, scope) in probes.items():
        highlighted = set()
        for word in sorted(set(candidates) | lists[kind]):
            chars = grammar.line(prefix + word + suffix)
            if span_has(chars, len(prefix), len(prefix) + len(word), scope):
                highlighted.add(word)
        print(f"   {kind}: reference.md {len(lists[kind])}, grammar {len(highlighted)}")
        for word in sorted(lists[kind] - highlighted):
            ck.fail(f"reference.md's {kind} {word!r} is not highlighted as {scope} in {prefix + word + suffix!r}")
        for word in sorted(highlighted - lists[kind]):
            ck.fail(f"the grammar highlights {word!r} as {scope}, but reference.md lists no such {kind}")
    for word in sorted(lists["function"]):
        line = f"x {word} (1)"
        chars = grammar.line(line)
        ck.check(not span_has_any(chars, 2, 2 + len(word), ["support.function"]),
                 f"{line!r}: a name with a space before '(' is no call (grammar/sdf.ebnf), yet {word!r} is a function")


# ---------------------------------------------------------------------------------------------
# 4. The examples, against a transcription of compiler/syntax/lexer.cpp


def lex(src):
    """compiler/syntax/lexer.cpp, step for step; comments kept as tokens."""
    tokens = []
    pos, n = 0, len(src)
    if src.startswith("\ufeff"):
        pos = 1

    def ident_start(c):
        return c.isascii() and (c.isalpha() or c == "_")

    def ident_char(c):
        return c.isascii() and (c.isalnum() or c == "_")

    def digit(c):
        return "0" <= c <= "9"

    def starts_number(at):
        return at < n and (digit(src[at]) or (src[at] == "." and at + 1 < n and digit(src[at + 1])))

    def glued():
        values = [t for t in tokens if t[0] != "comment"]
        if not values or pos == 0:
            return False
        kind, _, end, text = values[-1]
        return (kind in ("ident", "number", "bad_number") or (kind == "op" and text == ")")) and end == pos

    while pos < n:
        c = src[pos]
        begin = pos
        if c == "#":
            while pos < n and src[pos] != "\n":
                pos += 1
            tokens.append(("comment", begin, pos, src[begin:pos]))
        elif c == "\n":
            pos += 1
        elif c in " \t\r":
            pos += 1
        elif c in "{};":
            pos += 1
            tokens.append(("op", begin, pos, c))
        elif ident_start(c):
            while pos < n and ident_char(src[pos]):
                pos += 1
            tokens.append(("ident", begin, pos, src[begin:pos]))
        elif digit(c) or c == "." or (c in "-+" and starts_number(pos + 1) and not glued()):
            if src[pos] in "-+":
                pos += 1
            while pos < n and digit(src[pos]):
                pos += 1
            if pos < n and src[pos] == ".":
                pos += 1
                while pos < n and digit(src[pos]):
                    pos += 1
            if pos < n and src[pos] in "eE":
                save = pos
                pos += 1
                if pos < n and src[pos] in "-+":
                    pos += 1
                if pos < n and digit(src[pos]):
                    while pos < n and digit(src[pos]):
                        pos += 1
                else:
                    pos = save
            end = pos
            while pos < n and (ident_char(src[pos]) or src[pos] == "."):
                pos += 1
            text = src[begin:pos]
            bad = pos != end or text in (".", "-.", "+.")
            tokens.append(("bad_number" if bad else "number", begin, pos, text))
        elif c in "+-*/(),=":
            pos += 1
            tokens.append(("op", begin, pos, c))
        elif c == '"':
            pos += 1
            while pos < n and src[pos] != '"' and src[pos] != "\n":
                pos += 1
            if pos < n and src[pos] == '"':
                pos += 1
                tokens.append(("string", begin, pos, src[begin:pos]))
            else:
                tokens.append(("bad_string", begin, pos, src[begin:pos]))
        else:
            pos += 1
            tokens.append(("bad_char", begin, pos, c))
    return tokens


def check_against_lexer(ck, grammar, path, src, keywords):
    lines = src.split("\n")
    starts = []
    offset = 0
    for line in lines:
        starts.append(offset)
        offset += len(line) + 1
    scopes = grammar.tokenize(lines)
    wrong = 0
    line_index = 0
    for kind, begin, end, text in lex(src):
        while line_index + 1 < len(starts) and starts[line_index + 1] <= begin:
            line_index += 1
        chars = scopes[line_index]
        col = begin - starts[line_index]
        s, e = col, col + (end - begin)
        if kind == "comment":
            ok = span_has(chars, s, e, "comment.line", one_match=True)
        elif kind == "number":
            ok = span_has(chars, s, e, "constant.numeric")
        elif kind in ("bad_number", "bad_string", "bad_char"):
            ok = span_has(chars, s, e, "invalid.illegal")
        elif kind == "string":
            ok = span_has(chars, s, e, "string.quoted", one_match=False) and len({chars[i][1] for i in range(s, e)}) == 1
        elif kind == "op":
            ok = span_has(chars, s, e, "keyword.operator") or (
                span_has(chars, s, e, "punctuation") and not has_scope(chars[s][0], "punctuation.definition"))
        else:  # a name
            ok = len({chars[i][1] for i in range(s, e)}) == 1 and not span_has_any(
                chars, s, e, ["comment", "string", "constant.numeric", "invalid", "punctuation", "keyword.operator"])
            if text in keywords:
                ok = ok and span_has(chars, s, e, "keyword")
            elif span_has_any(chars, s, e, ["keyword"]):
                ok = False
        if not ok:
            wrong += 1
            if wrong <= 10:
                ck.fail(f"{path}:{line_index + 1}:{col + 1}: the lexer reads {kind} {text!r}, the grammar gives "
                        f"{describe(chars, s, e)}")
    return len(lex(src)), wrong


def find_line(ck, files, name, pattern):
    text = files.get(name)
    if text is None:
        ck.fail(f"examples/{name} is gone: update the samples in this test")
        return None
    for line in text.split("\n"):
        if re.search(pattern, line):
            return line
    ck.fail(f"examples/{name} has no line matching {pattern!r} any more: update the samples in this test")
    return None


def expect(ck, grammar, line, token, scope, nth=0, one_match=True, where=""):
    """The nth occurrence of token (as a whole word where it is one) in line has scope."""
    if line is None:
        return
    if FULL_WORD.match(token):
        found = [m.start() for m in re.finditer(r"(?<![A-Za-z0-9_.])" + re.escape(token) + r"(?![A-Za-z0-9_])", line)]
    else:
        found = [m.start() for m in re.finditer(re.escape(token), line)]
    if not ck.check(len(found) > nth, f"{where}{line!r} has no occurrence {nth + 1} of {token!r}"):
        return
    start = found[nth]
    chars = grammar.line(line)
    ck.check(span_has(chars, start, start + len(token), scope, one_match=one_match),
             f"{where}in {line!r}, {token!r} should be {scope}: {describe(chars, start, start + len(token))}")


def check_examples(ck, grammar, root, keywords, reference):
    ck.start("4. examples against the lexer")
    examples = os.path.join(root, "examples")
    files = {}
    for directory, _dirs, names in os.walk(examples):
        for name in sorted(names):
            if name.endswith(".sdf"):
                path = os.path.join(directory, name)
                with open(path, encoding="utf-8") as f:
                    files[os.path.relpath(path, examples)] = f.read()
    ck.check(files, f"no .sdf files under {examples}")
    total = wrong = 0
    for name in sorted(files):
        t, w = check_against_lexer(ck, grammar, "examples/" + name, files[name], keywords)
        total += t
        wrong += w
    print(f"   {len(files)} scenes, {total} tokens, {wrong} highlighted unlike the lexer reads them")

    ck.start("4b. tokens of the examples")
    line = find_line(ck, files, "showcase.sdf", r"^# Many features")
    if line is not None:
        chars = grammar.line(line)
        ck.check(span_has(chars, 0, len(line), "comment.line.number-sign"), f"{line!r} is not a comment")
        ck.check(span_has(chars, 0, 1, "punctuation.definition.comment", one_match=True), "'#' of a comment")
    line = find_line(ck, files, "showcase.sdf", r"^\s*sphere \{ radius 1; position 0 0\.9 0")
    expect(ck, grammar, line, "sphere", "support.type.primitive")
    expect(ck, grammar, line, "radius", "variable.other.property")
    expect(ck, grammar, line, "position", "variable.other.property")
    expect(ck, grammar, line, "0.9", "constant.numeric")
    expect(ck, grammar, line, "{", "punctuation.section.block.begin")
    expect(ck, grammar, line, ";", "punctuation.terminator")
    line = find_line(ck, files, "showcase.sdf", r"^directional_light \{ direction -0\.5 -1 ")
    expect(ck, grammar, line, "directional_light", "support.type.block")
    expect(ck, grammar, line, "direction", "variable.other.property")
    expect(ck, grammar, line, "-0.5", "constant.numeric")
    expect(ck, grammar, line, "-1", "constant.numeric")
    line = find_line(ck, files, "showcase.sdf", r"^material snow \{")
    expect(ck, grammar, line, "material", "support.type.block")
    expect(ck, grammar, line, "snow", "entity.name.label")
    line = find_line(ck, files, "showcase.sdf", r"material carrot \}")
    expect(ck, grammar, line, "material", "variable.other.property")
    expect(ck, grammar, line, "carrot", "variable.other")
    expect(ck, grammar, line, "-0.6", "constant.numeric")
    line = find_line(ck, files, "showcase.sdf", r"^\s*subtract box \{")
    expect(ck, grammar, line, "subtract", "keyword.other.combine")
    expect(ck, grammar, line, "box", "support.type.primitive")
    line = find_line(ck, files, "showcase.sdf", r"^param head_radius \{")
    expect(ck, grammar, line, "param", "support.type.block")
    expect(ck, grammar, line, "head_radius", "entity.name.label")
    expect(ck, grammar, line, "default", "variable.other.property")
    expect(ck, grammar, line, "min", "variable.other.property")
    line = find_line(ck, files, "colonnade.sdf", r'^include "')
    expect(ck, grammar, line, "include", "keyword.control.import")
    expect(ck, grammar, line, '"lib/stone.sdf"', "string.quoted.double", one_match=False)
    line = find_line(ck, files, "colonnade.sdf", r"^let spacing = ")
    expect(ck, grammar, line, "let", "keyword.other.let")
    expect(ck, grammar, line, "spacing", "variable.other.let")
    expect(ck, grammar, line, "=", "keyword.operator.assignment")
    expect(ck, grammar, line, "1.6", "constant.numeric")
    line = find_line(ck, files, "colonnade.sdf", r"^\s*column \{ position -1\.5 \* spacing 0 -row / 2; height height \}")
    expect(ck, grammar, line, "column", "entity.name.type.block")
    expect(ck, grammar, line, "-1.5", "constant.numeric")
    expect(ck, grammar, line, "*", "keyword.operator.arithmetic")
    expect(ck, grammar, line, "-", "keyword.operator.arithmetic", nth=1)  # -row: a sign before a name
    expect(ck, grammar, line, "row", "variable.other")
    expect(ck, grammar, line, "/", "keyword.operator.arithmetic")
    expect(ck, grammar, line, "height", "variable.other.property", nth=0)
    expect(ck, grammar, line, "height", "variable.other", nth=1)
    line = find_line(ck, files, os.path.join("lib", "stone.sdf"), r"^shape column\(")
    expect(ck, grammar, line, "shape", "keyword.other.shape")
    expect(ck, grammar, line, "column", "entity.name.function")
    expect(ck, grammar, line, "height", "variable.parameter")
    expect(ck, grammar, line, "radius", "variable.parameter")
    expect(ck, grammar, line, "3", "constant.numeric")
    expect(ck, grammar, line, "0.25", "constant.numeric")
    line = find_line(ck, files, os.path.join("lib", "stone.sdf"), r"cylinder \{ radius radius; height height - 0\.4")
    expect(ck, grammar, line, "cylinder", "support.type.primitive")
    expect(ck, grammar, line, "radius", "variable.other.property", nth=0)
    expect(ck, grammar, line, "radius", "variable.other", nth=1)
    expect(ck, grammar, line, "-", "keyword.operator.arithmetic")
    expect(ck, grammar, line, "0.4", "constant.numeric")
    line = find_line(ck, files, "fountain.sdf", r"^let c = cos\(pi / 4\)")
    expect(ck, grammar, line, "cos", "support.function")
    expect(ck, grammar, line, "pi", "support.constant")
    expect(ck, grammar, line, "(", "punctuation.section.parens.begin")
    m = re.search(r"#.*", line or "")
    if m:
        expect(ck, grammar, line, m.group(), "comment.line")

    ck.start("4c. numbers and operators as grammar/sdf.ebnf and reference.md write them")
    # The EBNF: "`0 -1 0` and `0 -h 0` are three values, `a - 1` and `a-1` one."
    expect(ck, grammar, "position 0 -1 0", "-1", "constant.numeric")
    expect(ck, grammar, "position 0 -h 0", "-", "keyword.operator.arithmetic")
    expect(ck, grammar, "position 0 -h 0", "h", "variable.other")
    expect(ck, grammar, "x a - 1", "-", "keyword.operator.arithmetic")
    expect(ck, grammar, "x a-1", "a", "variable.other")
    expect(ck, grammar, "x a-1", "-", "keyword.operator.arithmetic")
    expect(ck, grammar, "x a-1", "1", "constant.numeric")
    expect(ck, grammar, "x (a)-1", "-", "keyword.operator.arithmetic")
    expect(ck, grammar, "x 2-1", "-", "keyword.operator.arithmetic")
    expect(ck, grammar, "x (-1)", "-1", "constant.numeric")
    expect(ck, grammar, "x 1 +.5", "+.5", "constant.numeric")
    expect(ck, grammar, "x 2e", "2e", "invalid.illegal.numeric")  # lexer.cpp: glued letters
    expect(ck, grammar, "x 1.5x", "1.5x", "invalid.illegal.numeric")  # the EBNF's example
    expect(ck, grammar, "x -.y", "-", "keyword.operator.arithmetic")
    expect(ck, grammar, "sphere{radius 1}", "radius", "variable.other.property")
    expect(ck, grammar, "box_frame { }", "box_frame", "support.type.primitive")
    expect(ck, grammar, 'include "a#b.sdf" # c', '"a#b.sdf"', "string.quoted.double", one_match=False)
    expect(ck, grammar, 'include "a#b.sdf" # c', "# c", "comment.line")
    expect(ck, grammar, 'include "lib/x.sdf', '"lib/x.sdf', "invalid.illegal")
    expect(ck, grammar, "shape s(a = min(1, 2), b) { }", "b", "variable.parameter")
    expect(ck, grammar, "shape s(a = min(1, 2), b) { }", "2", "constant.numeric")
    m = re.search(r"Numbers:((?:\s*`[^`]+`,?)+)", reference)
    if ck.check(m, "reference.md has no 'Numbers:' examples any more"):
        for number in re.findall(r"`([^`]+)`", m.group(1)):
            expect(ck, grammar, f"x {number}", number, "constant.numeric", where="reference.md's number: ")
    m = re.search(r"glued\s+to\s+letters\s+or\s+to\s+another\s+point\s*\(([^)]*)\)", reference)
    if ck.check(m, "reference.md no longer gives examples of invalid numbers"):
        for number in re.findall(r"`([^`]+)`", m.group(1)):
            expect(ck, grammar, f"x {number}", number, "invalid.illegal.numeric", where="reference.md's invalid number: ")


# ---------------------------------------------------------------------------------------------
# 5. The VS Code manifest


def check_vscode(ck, grammar, root, grammar_path):
    manifest_path = os.path.join(root, "editors", "package.json")
    if not os.path.exists(manifest_path):
        return
    ck.start("5. editors/package.json")
    try:
        with open(manifest_path, encoding="utf-8") as f:
            manifest = json.load(f)
    except (OSError, ValueError) as e:
        ck.fail(f"editors/package.json: {e}")
        return
    folder = os.path.dirname(manifest_path)
    contributes = manifest.get("contributes", {})
    ck.check("vscode" in manifest.get("engines", {}), "editors/package.json needs engines.vscode")
    languages = {lang.get("id"): lang for lang in contributes.get("languages", [])}
    grammars = contributes.get("grammars", [])
    ck.check(grammars, "editors/package.json contributes no grammar")
    for g in grammars:
        path = os.path.normpath(os.path.join(folder, g.get("path", "")))
        ck.check(os.path.commonpath([folder, path]) == folder,
                 f"grammar path {g.get('path')!r} leaves the extension folder (VS Code wants it inside)")
        ck.check(os.path.exists(path) and os.path.samefile(path, os.path.join(root, "editors", "sdf.tmLanguage.json")),
                 f"grammar path {g.get('path')!r} is not editors/sdf.tmLanguage.json")
        ck.check(g.get("scopeName") == grammar.data.get("scopeName"),
                 f"package.json scopeName {g.get('scopeName')!r} differs from the grammar's {grammar.data.get('scopeName')!r}")
        lang = languages.get(g.get("language"))
        if not ck.check(lang is not None, f"grammar language {g.get('language')!r} is not among contributes.languages"):
            continue
        extensions = sorted(e.lstrip(".") for e in lang.get("extensions", []))
        ck.check(extensions == sorted(grammar.data.get("fileTypes", [])),
                 f"package.json extensions {extensions} differ from the grammar's fileTypes {grammar.data.get('fileTypes')}")
        config = lang.get("configuration")
        if config:
            try:
                with open(os.path.join(folder, config), encoding="utf-8") as f:
                    conf = json.load(f)
            except (OSError, ValueError) as e:
                ck.fail(f"{config}: {e}")
                continue
            comment = conf.get("comments", {}).get("lineComment", "")
            chars = grammar.line(comment + " text")
            ck.check(comment and span_has(chars, 0, len(comment) + 5, "comment.line"),
                     f"language-configuration lineComment {comment!r} does not start a comment in the grammar")
            for pair in conf.get("brackets", []):
                for c in pair:
                    chars = grammar.line(f"a {c} b")
                    ck.check(span_has(chars, 2, 3, "punctuation"), f"bracket {c!r} of {config} is no punctuation")


# ---------------------------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("root", help="the project's source directory")
    parser.add_argument("--grammar", default=os.environ.get("SDFC_TM_GRAMMAR"),
                        help="the TextMate grammar (default ROOT/editors/sdf.tmLanguage.json)")
    parser.add_argument("--ebnf", default=os.environ.get("SDFC_EBNF"), help="default ROOT/grammar/sdf.ebnf")
    parser.add_argument("--reference", default=os.environ.get("SDFC_REFERENCE"), help="default ROOT/grammar/reference.md")
    args = parser.parse_args()
    root = os.path.abspath(args.root)
    grammar_path = args.grammar or os.path.join(root, "editors", "sdf.tmLanguage.json")
    ebnf_path = args.ebnf or os.path.join(root, "grammar", "sdf.ebnf")
    reference_path = args.reference or os.path.join(root, "grammar", "reference.md")
    print(f"grammar:   {grammar_path}\nebnf:      {ebnf_path}\nreference: {reference_path}")

    ck = Checker()
    try:
        with open(grammar_path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        print(f"FAIL: cannot read the grammar {grammar_path}: {e}")
        return 1
    try:
        with open(ebnf_path, encoding="utf-8") as f:
            ebnf = Ebnf(f.read())
    except (OSError, ValueError) as e:
        print(f"FAIL: cannot read the EBNF {ebnf_path}: {e}")
        return 1
    try:
        with open(reference_path, encoding="utf-8") as f:
            reference = f.read()
    except OSError as e:
        print(f"FAIL: cannot read {reference_path}: {e}")
        return 1

    if not check_structure(ck, data):
        print(f"\n{len(ck.failures)} problem(s); the grammar's regexes must compile before the rest can be checked.")
        return 1
    grammar = Grammar(data)

    # Every word that could be a keyword or a built-in: the grammar's regexes, the documents, the examples.
    candidates = set()
    sources = []
    walk_rules({"patterns": data["patterns"]}, "", lambda r, _p: sources.extend(r.get(k, "") for k in ("match", "begin", "end")))
    for rule in data["repository"].values():
        walk_rules(rule, "", lambda r, _p: sources.extend(r.get(k, "") for k in ("match", "begin", "end")))
    for source in sources:
        candidates |= set(WORD.findall(re.sub(r"\\.", " ", source)))
    candidates |= set(WORD.findall(re.sub(r"\(\*.*?\*\)", " ", ebnf.text, flags=re.S)))
    candidates |= set(re.findall(r"`([A-Za-z_][A-Za-z0-9_]*)", reference))
    for directory, _dirs, names in os.walk(os.path.join(root, "examples")):
        for name in names:
            if name.endswith(".sdf"):
                with open(os.path.join(directory, name), encoding="utf-8") as f:
                    candidates |= set(WORD.findall(f.read()))

    keywords = check_keywords(ck, grammar, ebnf, candidates)
    lists = reference_lists(ck, reference, ebnf)
    builtins = set().union(*lists.values())
    check_token_rules(ck, grammar, ebnf, set(keywords), builtins)
    check_builtins(ck, grammar, lists, candidates)
    check_examples(ck, grammar, root, set(keywords), reference)
    check_vscode(ck, grammar, root, grammar_path)

    if ck.failures:
        print(f"\n{len(ck.failures)} problem(s): the TextMate grammar {grammar_path} and the language "
              f"({ebnf_path}, {reference_path}, the examples) have drifted apart; see FAIL above.")
        return 1
    print("\nOK: the TextMate grammar matches grammar/sdf.ebnf, grammar/reference.md and the examples.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
