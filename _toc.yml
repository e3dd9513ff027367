# Table of contents: one chapter per exercise of the exam.
format: jb-book
root: book/intro
chapters:
  - file: book/exercise1
  - file: book/exercise2
  - file: book/exercise3
  - file: book/exercise4
  - file: book/exercise5
  - file: book/api
