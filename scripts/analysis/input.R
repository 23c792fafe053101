# Reading the report's input files: every problem is one input_error naming
# the file, the line and the column (docs/report.md "Bad input"); report.R
# prints it as one line and exits with 2.

input_error <- function(file, line, field, reason) {
  where <- if (line > 0) paste0(file, ":", line) else file
  parts <- c(where, field, reason)
  msg <- paste(parts[nzchar(parts)], collapse = ": ")
  structure(class = c("input_error", "error", "condition"),
            list(message = msg, call = NULL))
}

fail_input <- function(file, line, field, reason) {
  stop(input_error(file, line, field, reason))
}

# a value as an error message quotes it: cut, so that a huge field does
# not flood the terminal
quoted <- function(value) {
  if (nchar(value) > 60) value <- paste0(substr(value, 1, 60), "...")
  paste0("'", value, "'")
}

column_label <- function(name, index) sprintf("column %d (%s)", index, name)

# a CSV of plain fields (double quotes allowed around a field without a
# line break inside), read as text: a data frame of character columns and,
# in attribute "lines", the file's line of each row
read_csv_text <- function(path) {
  if (!file.exists(path) || dir.exists(path)) fail_input(path, 0, "", "no such file")
  lines <- readLines(path, warn = FALSE, encoding = "UTF-8")
  while (length(lines) > 0 && !nzchar(trimws(lines[length(lines)]))) {
    lines <- lines[-length(lines)]
  }
  if (length(lines) == 0) fail_input(path, 0, "", "empty file: no header line")
  blank <- which(!nzchar(trimws(lines)))
  if (length(blank) > 0) fail_input(path, blank[1], "", "empty line")
  fields <- count.fields(textConnection(lines), sep = ",", quote = "\"",
                         blank.lines.skip = FALSE, comment.char = "")
  bad <- which(is.na(fields) | fields != fields[1])
  if (length(bad) > 0) {
    fail_input(path, bad[1], "", sprintf("%s fields, the header has %d",
                                         ifelse(is.na(fields[bad[1]]), "unbalanced quotes in the",
                                                as.character(fields[bad[1]])), fields[1]))
  }
  d <- read.csv(text = lines, colClasses = "character", check.names = FALSE,
                na.strings = character(0), strip.white = TRUE, comment.char = "",
                blank.lines.skip = FALSE)
  dup <- which(duplicated(names(d)))
  if (length(dup) > 0) fail_input(path, 1, column_label(names(d)[dup[1]], dup[1]), "repeated column")
  attr(d, "lines") <- seq_len(nrow(d)) + 1L
  d
}

require_columns <- function(d, path, needed) {
  for (name in needed) {
    if (!(name %in% names(d))) {
      fail_input(path, 1, "", sprintf("no column '%s' (the header needs %s)", name,
                                       paste(needed, collapse = ", ")))
    }
  }
}

# a decimal number, as the experiment prints them; "", NA and nan are a
# missing value (a measure a trial could not compute)
kNumberPattern <- "^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$"
kMissingValues <- c("", "NA", "nan", "NaN", "null")

numeric_column <- function(d, path, name, allow_missing = TRUE) {
  text <- d[[name]]
  missing <- text %in% kMissingValues
  bad <- which(!missing & !grepl(kNumberPattern, text))
  if (!allow_missing) bad <- sort(c(bad, which(missing)))
  if (length(bad) > 0) {
    i <- bad[1]
    fail_input(path, attr(d, "lines")[i], column_label(name, match(name, names(d))),
               paste("not a number:", quoted(text[i])))
  }
  value <- rep(NA_real_, length(text))
  value[!missing] <- as.numeric(text[!missing])
  value
}

nonempty_column <- function(d, path, name) {
  bad <- which(!nzchar(d[[name]]))
  if (length(bad) > 0) {
    fail_input(path, attr(d, "lines")[bad[1]], column_label(name, match(name, names(d))),
               "empty value")
  }
  d[[name]]
}
