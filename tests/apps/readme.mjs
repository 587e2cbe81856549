// Reads README.md's "Using it in a web app" section (between the markers
// <!-- web-app:begin --> and <!-- web-app:end -->) into what the apps run:
//
//   - a fenced block whose first line is a comment naming a file
//     (`// main.js`, `# build.sh`, `<!-- index.html -->`) is that file, whole
//     and unchanged, comment line included;
//   - the lines of a ```sh block are commands (a trailing `# …` is a comment);
//   - a code span holding a script tag (`<script …></script>`) in the prose is
//     the tag a page uses to load the app.
//
// Sections are the `### ` headings; the text before the first one is the
// intro, whose files every section shares (a section's own file of the same
// name wins).
import { readFileSync } from "node:fs";

const BEGIN = "<!-- web-app:begin -->";
const END = "<!-- web-app:end -->";
const FILE_COMMENT = [/^\/\/\s*([\w./-]+\.\w+)\s*$/, /^#\s*([\w./-]+\.\w+)\s*$/, /^<!--\s*([\w./-]+\.\w+)\s*-->\s*$/];
const SHELL = new Set(["sh", "bash", "shell", "console"]);

/** The file name a block's first line names, or null. */
function fileName(firstLine) {
  for (const re of FILE_COMMENT) {
    const m = re.exec(firstLine);
    if (m) return m[1];
  }
  return null;
}

/** A command line's command, without its trailing comment. */
export function commandOf(line) {
  return line.replace(/\s+#.*$/, "").trim();
}

/**
 * Parses the section. Returns { intro, sections: Map(title → section) }, each
 * section { title, files: Map(name → text), commands: [line], tags: [tag] }.
 */
export function parseWebApp(markdown) {
  const begin = markdown.indexOf(BEGIN);
  const end = markdown.indexOf(END);
  if (begin < 0 || end < begin) throw new Error(`README.md has no ${BEGIN} … ${END} section`);
  const lines = markdown.slice(begin + BEGIN.length, end).split("\n");
  const make = (title) => ({ title, files: new Map(), commands: [], tags: [] });
  const intro = make("");
  const sections = new Map();
  let current = intro;
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    const heading = /^###\s+(.*\S)\s*$/.exec(line);
    if (heading) {
      current = make(heading[1]);
      if (sections.has(current.title)) throw new Error(`README web-app section: heading "${current.title}" twice`);
      sections.set(current.title, current);
      continue;
    }
    const fence = /^```(\S*)/.exec(line);
    if (fence) {
      const body = [];
      for (i++; i < lines.length && !/^```\s*$/.test(lines[i]); i++) body.push(lines[i]);
      if (i >= lines.length) throw new Error("README web-app section: a code block is not closed");
      const language = fence[1];
      if (SHELL.has(language)) {
        for (const command of body) if (commandOf(command) !== "") current.commands.push(command);
        continue;
      }
      const name = body.length > 0 ? fileName(body[0]) : null;
      if (name === null) throw new Error(`README web-app section "${current.title}": a ${language} block names no file on its first line`);
      if (current.files.has(name)) throw new Error(`README web-app section "${current.title}": ${name} twice`);
      current.files.set(name, body.join("\n") + "\n");
      continue;
    }
    for (const m of line.matchAll(/`(<script\b[^`]*><\/script>)`/g)) current.tags.push(m[1]);
  }
  return { intro, sections };
}

export function readWebApp(readmePath) {
  return parseWebApp(readFileSync(readmePath, "utf8"));
}
