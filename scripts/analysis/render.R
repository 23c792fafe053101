# The report as a list of blocks (headings, paragraphs, tables, figures),
# written as Markdown beside its PNG files and as one self-contained HTML
# page (the figures inlined as data: URIs).

block_heading <- function(text, level = 2) list(type = "heading", text = text, level = level)
block_text <- function(text) list(type = "text", text = text)
block_list <- function(items) list(type = "list", items = items)
block_table <- function(cells, caption, note = "") {
  list(type = "table", cells = cells, caption = caption, note = note)
}
block_figure <- function(file, caption) list(type = "figure", file = file, caption = caption)

md_cell <- function(x) gsub("|", "\\|", x, fixed = TRUE)

md_table <- function(b) {
  head <- paste0("| ", paste(md_cell(names(b$cells)), collapse = " | "), " |")
  rule <- paste0("|", paste(rep("---", ncol(b$cells)), collapse = "|"), "|")
  body <- apply(b$cells, 1, function(r) paste0("| ", paste(md_cell(r), collapse = " | "), " |"))
  out <- c(paste0("**", b$caption, "**"), "", head, rule, body)
  if (nzchar(b$note)) out <- c(out, "", b$note)
  c(out, "")
}

md_block <- function(b) {
  switch(b$type,
         heading = c(paste(strrep("#", b$level), b$text), ""),
         text = c(b$text, ""),
         list = c(paste("-", b$items), ""),
         table = md_table(b),
         figure = c(sprintf("![%s](%s)", b$caption, b$file), "", paste0("*", b$caption, "*"), ""))
}

write_markdown <- function(blocks, path) {
  writeLines(unlist(lapply(blocks, md_block)), path, useBytes = TRUE)
}

html_escape <- function(x) {
  x <- gsub("&", "&amp;", x, fixed = TRUE)
  x <- gsub("<", "&lt;", x, fixed = TRUE)
  gsub(">", "&gt;", x, fixed = TRUE)
}

kBase64 <- strsplit("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/", "")[[1]]

base64_file <- function(path) {
  bytes <- as.integer(readBin(path, "raw", file.info(path)$size))
  pad <- (3 - length(bytes) %% 3) %% 3
  b <- matrix(c(bytes, rep(0L, pad)), nrow = 3)
  n <- b[1, ] * 65536L + b[2, ] * 256L + b[3, ]
  idx <- rbind(bitwShiftR(n, 18), bitwAnd(bitwShiftR(n, 12), 63L), bitwAnd(bitwShiftR(n, 6), 63L),
               bitwAnd(n, 63L))
  chars <- kBase64[as.vector(idx) + 1L]
  if (pad > 0) chars[(length(chars) - pad + 1):length(chars)] <- "="
  paste(chars, collapse = "")
}

html_table <- function(b) {
  row <- function(cells, tag) paste0("<tr>", paste0("<", tag, ">", html_escape(cells), "</", tag, ">",
                                                   collapse = ""), "</tr>")
  body <- apply(b$cells, 1, function(r) row(r, "td"))
  out <- c("<table>", paste0("<caption>", html_escape(b$caption), "</caption>"),
           row(names(b$cells), "th"), body, "</table>")
  if (nzchar(b$note)) out <- c(out, paste0("<p class=\"note\">", html_escape(b$note), "</p>"))
  out
}

html_block <- function(b, dir) {
  switch(b$type,
         heading = sprintf("<h%d>%s</h%d>", b$level, html_escape(b$text), b$level),
         text = paste0("<p>", html_escape(b$text), "</p>"),
         list = c("<ul>", paste0("<li>", html_escape(b$items), "</li>"), "</ul>"),
         table = html_table(b),
         figure = c("<figure>", sprintf("<img alt=\"%s\" src=\"data:image/png;base64,%s\">",
                                        html_escape(b$caption), base64_file(file.path(dir, b$file))),
                    paste0("<figcaption>", html_escape(b$caption), "</figcaption>"), "</figure>"))
}

kHtmlStyle <- paste(
  "body{font-family:sans-serif;max-width:60em;margin:2em auto;padding:0 1em;line-height:1.4}",
  "table{border-collapse:collapse;margin:1em 0}",
  "td,th{border:1px solid #999;padding:.2em .5em;text-align:right}",
  "td:first-child,th:first-child{text-align:left}",
  "caption{font-weight:bold;text-align:left;padding:.3em 0}",
  "img{max-width:100%}", ".note{font-size:90%}")

write_html <- function(blocks, path, dir, title) {
  body <- unlist(lapply(blocks, html_block, dir = dir))
  page <- c("<!DOCTYPE html>", "<html lang=\"en\">", "<head>", "<meta charset=\"utf-8\">",
            paste0("<title>", html_escape(title), "</title>"), paste0("<style>", kHtmlStyle, "</style>"),
            "</head>", "<body>", body, "</body>", "</html>")
  writeLines(page, path, useBytes = TRUE)
}
